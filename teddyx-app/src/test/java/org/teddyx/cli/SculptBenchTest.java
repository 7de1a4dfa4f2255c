package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * {@code ./teddyx bench sculpt}: every phase runs its ticks on the servo thread, warmed up or not as
 * its row says, and the ratios are printed.
 */
class SculptBenchTest {
    @Test
    void everyPhaseRunsItsTicksOnTheServoThreadAndTheRatiosArePrinted() {
        String[] r = run("bench", "sculpt", "--seconds", "1", "--grid", "12");
        assertEquals("0", r[0], r[1] + r[2]);
        assertTrue(r[1].contains("servo thread: the HDAL's, real-time (SCHED_FIFO) "), r[1]);
        // The peer and the "not warmed up" rows run without warm-ups, the others with them (their
        // last column: the mean warm-up, us).
        String[] cold = {"no edits, every contact (peer)", "no edits, not warmed up", "carving, every contact (peer)",
            "carving, not warmed up"};
        String[] warmed = {"no edits", "carving (worker stamping)", "no edits, carved figure", "fixed work, no-edits p50 (machine)",
            "fixed work, carving p50 (machine)"};
        for (String phase : cold) {
            assertRow(r[1], phase, "-");
        }
        for (String phase : warmed) {
            assertRow(r[1], phase, "[0-9]+\\.[0-9]");
        }
        assertTrue(r[1].matches("(?s).*p99 against the peer \\(every contact\\), neither warmed up: [0-9.]+ without edits, "
                + "[0-9.]+ while carving.*"), r[1]);
        assertTrue(r[1].matches("(?s).*p99 warmed up / not warmed up: [0-9.]+ without edits, [0-9.]+ while carving.*"), r[1]);
        assertTrue(r[1].matches("(?s).*p99 against fixed work of the same p50 \\(the machine's tail\\): [0-9.]+ without edits, "
                + "[0-9.]+ while carving.*"), r[1]);
        // The carving phase carved: steps ran and haptic models were swapped in.
        Matcher carving = Pattern.compile("carving: (\\d+) steps \\([0-9]+/s\\), (\\d+) haptic models swapped in").matcher(r[1]);
        assertTrue(carving.find(), r[1]);
        assertTrue(Integer.parseInt(carving.group(1)) > 0 && Integer.parseInt(carving.group(2)) > 0, r[1]);
    }

    /**
     * A row of 1000 ticks with a positive median, a p99 at least that, the given warm-up column (if
     * a time, above 0), and the servo thread's busy time.
     */
    private static void assertRow(String output, String phase, String warmUp) {
        Matcher m = Pattern.compile("(?m)^" + Pattern.quote(phase) + " +(\\d+) +([0-9.]+) +([0-9.]+) +[0-9.]+ +[0-9.]+ +\\d+ +("
                + warmUp + ") +([0-9.]+)$").matcher(output);
        assertTrue(m.find(), phase + "\n" + output);
        assertEquals(1000, Integer.parseInt(m.group(1)), phase);
        assertTrue(Double.parseDouble(m.group(2)) > 0 && Double.parseDouble(m.group(3)) >= Double.parseDouble(m.group(2)),
                phase + "\n" + output);
        assertTrue(m.group(4).equals("-") || Double.parseDouble(m.group(4)) > 0, "warm-ups ran: " + phase + "\n" + output);
        // Busy at least for about the tick's median.
        double busy = Double.parseDouble(m.group(5));
        assertTrue(busy >= 0.5 * Double.parseDouble(m.group(2)), "busy " + busy + " us: " + phase + "\n" + output);
    }
}
