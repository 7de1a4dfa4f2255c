package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/** {@code ./teddyx bench sculpt}: every phase runs its ticks on the servo thread, and the ratios are printed. */
class SculptBenchTest {
    @Test
    void everyPhaseRunsItsTicksOnTheServoThreadAndTheRatiosArePrinted() {
        String[] r = run("bench", "sculpt", "--seconds", "1", "--grid", "12");
        assertEquals("0", r[0], r[1] + r[2]);
        assertTrue(r[1].contains("servo thread: the HDAL's, real-time (SCHED_FIFO) "), r[1]);
        for (String phase : new String[] {"no edits, every contact (peer)", "no edits", "carving, every contact (peer)",
            "carving (worker stamping)", "no edits, carved figure", "fixed work, no-edits p50 (machine)",
            "fixed work, carving p50 (machine)"}) {
            Matcher m = Pattern.compile("(?m)^" + Pattern.quote(phase) + " +(\\d+) +([0-9.]+) +([0-9.]+) ").matcher(r[1]);
            assertTrue(m.find(), phase + "\n" + r[1]);
            assertEquals(1000, Integer.parseInt(m.group(1)), phase);
            assertTrue(Double.parseDouble(m.group(2)) > 0 && Double.parseDouble(m.group(3)) >= Double.parseDouble(m.group(2)),
                    phase + "\n" + r[1]);
        }
        assertTrue(r[1].matches("(?s).*p99 against the peer \\(every contact\\): [0-9.]+ without edits, [0-9.]+ while carving.*"), r[1]);
        assertTrue(r[1].matches("(?s).*p99 against fixed work of the same p50 \\(the machine's tail\\): [0-9.]+ without edits, "
                + "[0-9.]+ while carving.*"), r[1]);
        // The carving phase carved: steps ran and haptic models were swapped in.
        Matcher carving = Pattern.compile("carving: (\\d+) steps \\([0-9]+/s\\), (\\d+) haptic models swapped in").matcher(r[1]);
        assertTrue(carving.find(), r[1]);
        assertTrue(Integer.parseInt(carving.group(1)) > 0 && Integer.parseInt(carving.group(2)) > 0, r[1]);
    }
}
