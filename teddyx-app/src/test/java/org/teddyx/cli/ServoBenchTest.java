package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * The bench's options, output and accounting. How fast the loop ticks and how late it wakes are
 * the bench's figures, measured on a quiet machine; a test only runs its code path, with a short
 * phase counted in ticks.
 */
class ServoBenchTest {

    @Test
    void badSecondsOrTicksAreUsageErrorsNamingTheValue() {
        String[] r = run("bench", "servo", "--seconds", "soon");
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--seconds 'soon': expected a whole number of seconds"), r[2]);
        r = run("bench", "servo", "--ticks", "0");
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--ticks '0': must be at least 1"), r[2]);
    }

    @Test
    void aRunOfNTicksPrintsTheUpcallCostAndBothPhases_eachOfAtLeastNTicksWithOrderedPercentiles() {
        String[] r = run("bench", "servo", "--ticks", "100");
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].startsWith("servo bench: 100 ticks per phase, "), r[1]);
        assertTrue(r[1].matches("(?s).*upcall doIt\\(\\) from native: [0-9.]+ ns/call; plain Java->native call \\(peer\\).*"),
                r[1]);
        assertTrue(r[1].matches("(?s).*servo thread real-time \\(SCHED_FIFO\\): (yes|no)\n.*"), r[1]);
        String number = "([0-9]+(?:\\.[0-9]+)?)";
        for (String phase : new String[] {"idle", "garbage"}) {
            Matcher m = Pattern.compile("(?m)^" + phase + " +(\\d+) +(\\d+) +" + number + " +" + number + " +" + number + " +" + number + "$")
                    .matcher(r[1]);
            assertTrue(m.find(), phase + ":\n" + r[1]);
            // The phase ends once the loop has counted its ticks: the snapshot after it has them all.
            assertTrue(Long.parseLong(m.group(1)) >= 100, phase + ": " + m.group(1) + " ticks\n" + r[1]);
            double p50 = Double.parseDouble(m.group(3)), p99 = Double.parseDouble(m.group(4)), max = Double.parseDouble(m.group(5));
            assertTrue(p50 <= p99 && p99 <= max, phase + ": p50 " + p50 + ", p99 " + p99 + ", max " + max + "\n" + r[1]);
        }
        assertTrue(r[1].matches("(?s).*p99 jitter loaded/idle: .*"), r[1]);
    }
}
