package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/** {@code ./teddyx example wall}: the falcon-jni example behind the command line, and its usage errors. */
class ExampleCommandTest {
    @Test
    void exampleWallRunsTheVirtualWallForTheTicksAsked() {
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        PrintStream original = System.out;
        System.setOut(new PrintStream(captured, true, StandardCharsets.UTF_8));
        String[] r;
        try {
            r = CliRun.run("example", "wall", "300");
        } finally {
            System.setOut(original);
        }
        assertEquals("0", r[0], r[2]);
        String printed = captured.toString(StandardCharsets.UTF_8);
        assertTrue(printed.startsWith("after 300 ticks: "), printed);
        assertTrue(printed.contains(" mm into the wall, which pushes back "), printed);
    }

    @Test
    void anUnknownExampleOrABadTickCountIsAUsageError() {
        String[] r = CliRun.run("example", "sphere");
        assertEquals("2", r[0]);
        assertEquals("teddyx example: the one example is 'wall', not 'sphere' (see teddyx example --help)"
                + System.lineSeparator(), r[2]);
        r = CliRun.run("example", "wall", "0");
        assertEquals("2", r[0]);
        assertEquals("teddyx example: TICKS is a whole number from 1 to 9999999, got '0' (see teddyx example --help)"
                + System.lineSeparator(), r[2]);
        assertEquals("2", CliRun.run("example")[0]);
        assertEquals("2", CliRun.run("example", "wall", "10", "more")[0]);
    }
}
