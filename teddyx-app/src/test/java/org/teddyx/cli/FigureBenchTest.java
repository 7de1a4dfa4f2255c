package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/** {@code ./teddyx bench figure}: one timing line per route and size, and each figure's quality. */
class FigureBenchTest {
    @Test
    void everyRouteAndSizeGetsAMedianAndP90AndTheBeautifiedFigureIsBetterShaped() {
        String[] r = run("bench", "figure", "--runs", "2", "--warm-ups", "0");
        assertEquals("0", r[0], r[1] + r[2]);
        for (String route : new String[] {"faithful", "faithful, refined", "beautified"}) {
            for (int points : new int[] {300, 3000}) {
                Matcher m = Pattern.compile("(?m)^" + Pattern.quote(route) + " " + points
                        + " points: median ([0-9.]+) ms, p90 ([0-9.]+) ms \\((\\d+) points after the filter, (\\d+) triangles\\)$")
                        .matcher(r[1]);
                assertTrue(m.find(), route + " " + points + "\n" + r[1]);
                assertTrue(Double.parseDouble(m.group(1)) > 0 && Double.parseDouble(m.group(2)) >= Double.parseDouble(m.group(1)),
                        r[1]);
                int kept = Integer.parseInt(m.group(3));
                assertTrue(kept > 20 && kept <= points, "the window's filter ran: " + kept);
                assertTrue(Integer.parseInt(m.group(4)) > 0, r[1]);
            }
        }
        Matcher first = Pattern.compile("(?m)^the first figure of each route in this JVM \\(300 points, before the JIT has compiled it\\): "
                + "faithful ([0-9.]+) ms, faithful, refined ([0-9.]+) ms, beautified ([0-9.]+) ms$").matcher(r[1]);
        assertTrue(first.find(), r[1]);
        assertTrue(Double.parseDouble(first.group(3)) > 0, r[1]);
        assertTrue(r[1].contains("2 runs after 0 warm-ups"), r[1]);
        double beautified = smallestAngleP5(r[1], "beautified 300 points");
        double faithful = smallestAngleP5(r[1], "faithful 300 points");
        assertTrue(beautified >= 25 && beautified > faithful, r[1]);
    }

    @Test
    void aBadOptionIsAUsageError() {
        String[] r = run("bench", "figure", "--runs", "0");
        assertEquals("2", r[0], r[1] + r[2]);
        assertTrue(r[2].contains("--runs"), r[2]);
    }

    private static double smallestAngleP5(String out, String line) {
        Matcher m = Pattern.compile("(?m)^" + Pattern.quote(line) + ": .*smallest angle min [0-9.]+ p5 ([0-9.]+) deg").matcher(out);
        assertTrue(m.find(), line + "\n" + out);
        return Double.parseDouble(m.group(1));
    }
}
