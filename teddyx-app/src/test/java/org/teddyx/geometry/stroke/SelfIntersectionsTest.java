package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.TestPolygons;

/** The O(n log n) sweep agrees with the brute-force test of every pair of segments. */
class SelfIntersectionsTest {
    /** Brute force: does any pair of segments share a point it must not? */
    private static boolean bruteForceTouches(double[] x, double[] y) {
        int n = x.length;
        for (int k = 0; k + 1 < n; k++) {
            // a point repeated anywhere
            for (int j = k + 1; j < n; j++) {
                if (x[k] == x[j] && y[k] == y[j]) {
                    return true;
                }
            }
        }
        SelfIntersections probe = probe(x, y);
        for (int s = 0; s < n; s++) {
            for (int t = s + 1; t < n; t++) {
                if (probe.forbiddenContact(s, t)) {
                    return true;
                }
            }
        }
        return false;
    }

    private static SelfIntersections probe(double[] x, double[] y) {
        try {
            var c = SelfIntersections.class.getDeclaredConstructor(double[].class, double[].class);
            c.setAccessible(true);
            return c.newInstance(x, y);
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
    }

    /** Random loops on a 6 x 6 integer grid: full of collinear overlaps, touches and crossings. */
    @Test
    void sweepAgreesWithBruteForceOnDegenerateGridLoops() {
        Random rnd = new Random(21);
        int simple = 0, notSimple = 0;
        for (int k = 0; k < 20000; k++) {
            int n = 3 + rnd.nextInt(7);
            double[] x = new double[n], y = new double[n];
            for (int i = 0; i < n; i++) {
                x[i] = rnd.nextInt(6);
                y[i] = rnd.nextInt(6);
            }
            Stroke s = Stroke.of(x, y, null).withoutRepeats();
            if (s.size() < 3) {
                continue;
            }
            boolean expected = bruteForceTouches(s.xs(), s.ys());
            assertEquals(expected, SelfIntersections.find(s.xs(), s.ys()).isPresent(), "loop " + s.points());
            if (expected) {
                notSimple++;
            } else {
                simple++;
            }
        }
        assertTrue(simple > 500 && notSimple > 500, simple + " simple, " + notSimple + " not");
    }

    @Test
    void largeSimpleStrokesAreSimpleAndOneMovedPointIsCaught() {
        Random rnd = new Random(22);
        Stroke blob = TestPolygons.blob(rnd, 100_000, 0.8);
        assertTrue(SelfIntersections.find(blob.xs(), blob.ys()).isEmpty());
        double[] x = blob.xs(), y = blob.ys();
        // Pull one point out beyond the far side of the blob: its two segments now cross that side.
        x[500] = 400 + 3 * (x[50_500] - 400);
        y[500] = 300 + 3 * (y[50_500] - 300);
        var contact = SelfIntersections.find(x, y);
        assertTrue(contact.isPresent());
        assertTrue(probe(x, y).forbiddenContact(contact.get().first(), contact.get().second()), contact.get().toString());
    }
}
