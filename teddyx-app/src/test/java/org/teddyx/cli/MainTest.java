package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The command line's front door: help for each command, and one line for a usage error. */
class MainTest {
    @Test
    void everyCommandsHelpPrintsItsSynopsisAndSucceeds() {
        for (Command c : Main.commands()) {
            String[] r = CliRun.run(c.name(), "--help");
            assertEquals("0", r[0], c.name() + ": " + r[2]);
            assertTrue(r[1].startsWith("usage: teddyx " + c.synopsis() + System.lineSeparator()), r[1]);
            assertTrue(r[1].contains(c.summary()), r[1]);
            assertEquals("", r[2]);
        }
    }

    @Test
    void aUsageErrorIsOneLinePointingToTheCommandsHelp() {
        String[] r = CliRun.run("refine", "--frob");
        assertEquals("2", r[0]);
        assertEquals("teddyx refine: unexpected argument '--frob' (see teddyx refine --help)" + System.lineSeparator(), r[2]);
    }
}
