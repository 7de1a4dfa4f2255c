package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

class ServoBenchTest {

    @Test
    void badSecondsIsAUsageErrorNamingTheValue() {
        String[] r = run("bench", "servo", "--seconds", "soon");
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--seconds soon: expected a whole number of seconds"), r[2]);
    }

    @Test
    void oneSecondRunPrintsUpcallCostAndBothPhasesWhoseTicksAddUp() {
        String[] r = run("bench", "servo", "--seconds", "1");
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].matches("(?s).*upcall doIt\\(\\) from native: [0-9.]+ ns/call; plain Java->native call \\(peer\\).*"),
                r[1]);
        for (String phase : new String[] {"idle", "garbage"}) {
            Matcher m = Pattern.compile("(?m)^" + phase + " +(\\d+) +(\\d+) ").matcher(r[1]);
            assertTrue(m.find(), r[1]);
            // Ticks run plus deadlines missed cover the second the phase lasted (one period either side).
            long covered = Long.parseLong(m.group(1)) + Long.parseLong(m.group(2));
            assertTrue(covered >= 980 && covered <= 1100, phase + ": " + covered + " ticks in 1 s\n" + r[1]);
        }
    }
}
