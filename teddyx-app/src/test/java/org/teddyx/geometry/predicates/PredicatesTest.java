package org.teddyx.geometry.predicates;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The predicates' signs equal those of the determinants computed exactly in BigDecimal. */
class PredicatesTest {
    private static BigDecimal d(double v) {
        return new BigDecimal(v);
    }

    private static int exactOrient(double ax, double ay, double bx, double by, double cx, double cy) {
        return d(ax).subtract(d(cx)).multiply(d(by).subtract(d(cy)))
                .subtract(d(ay).subtract(d(cy)).multiply(d(bx).subtract(d(cx)))).signum();
    }

    private static int exactIncircle(double[] p) {
        BigDecimal[][] m = new BigDecimal[3][3];
        for (int i = 0; i < 3; i++) {
            BigDecimal dx = d(p[2 * i]).subtract(d(p[6])), dy = d(p[2 * i + 1]).subtract(d(p[7]));
            m[i][0] = dx;
            m[i][1] = dy;
            m[i][2] = dx.multiply(dx).add(dy.multiply(dy));
        }
        BigDecimal det = m[0][0].multiply(m[1][1].multiply(m[2][2]).subtract(m[1][2].multiply(m[2][1])))
                .subtract(m[0][1].multiply(m[1][0].multiply(m[2][2]).subtract(m[1][2].multiply(m[2][0]))))
                .add(m[0][2].multiply(m[1][0].multiply(m[2][1]).subtract(m[1][1].multiply(m[2][0]))));
        return det.signum();
    }

    /** Points a few ulps off a line, where plain floating point gets the sign wrong. */
    @Test
    void orientationOfNearlyCollinearPointsIsExact() {
        Random rnd = new Random(11);
        int wrongNaive = 0;
        for (int k = 0; k < 20000; k++) {
            double ax = 0.5 + rnd.nextDouble(), ay = 0.5 + rnd.nextDouble();
            double bx = 12 + rnd.nextDouble(), by = 12 + rnd.nextDouble();
            double t = rnd.nextDouble();
            double cx = ax + t * (bx - ax), cy = ay + t * (by - ay);
            for (int j = rnd.nextInt(4); j > 0; j--) {
                cx = rnd.nextBoolean() ? Math.nextUp(cx) : Math.nextDown(cx);
            }
            int expected = exactOrient(ax, ay, bx, by, cx, cy);
            assertEquals(expected, Predicates.orient2d(ax, ay, bx, by, cx, cy), "orient2d at " + k);
            assertEquals(expected, Predicates.exactOrient2d(ax, ay, bx, by, cx, cy), "exact orient2d at " + k);
            double naive = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
            if ((int) Math.signum(naive) != expected) {
                wrongNaive++;
            }
        }
        // The test only proves something if plain floating point fails on these inputs.
        org.junit.jupiter.api.Assertions.assertTrue(wrongNaive > 0, "inputs were not hard enough");
    }

    /** Points a few ulps off a common circle (and exactly cocircular integer points). */
    @Test
    void inCircleOfNearlyCocircularPointsIsExact() {
        Random rnd = new Random(12);
        for (int k = 0; k < 5000; k++) {
            double cx = rnd.nextDouble() * 100, cy = rnd.nextDouble() * 100, r = 1 + rnd.nextDouble() * 50;
            double[] p = new double[8];
            double base = rnd.nextDouble();
            for (int i = 0; i < 4; i++) {
                double a = base + i * (1.3 + 0.2 * rnd.nextDouble());
                p[2 * i] = cx + r * Math.cos(a);
                p[2 * i + 1] = cy + r * Math.sin(a);
            }
            p[6] = rnd.nextBoolean() ? Math.nextUp(p[6]) : Math.nextDown(p[6]);
            assertEquals(exactIncircle(p), Predicates.incircle(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]), "incircle at " + k);
        }
        // Centred on the origin, so differences cross zero and binades and round (the adaptive
        // stage's bound, then the exact fallback), or far from it, where they are exact.
        for (int k = 0; k < 5000; k++) {
            double cx = k % 2 == 0 ? 0 : 1e6, r = 1e-3 + rnd.nextDouble() * 1e3;
            double[] p = new double[8];
            double base = rnd.nextDouble();
            for (int i = 0; i < 4; i++) {
                double a = base + i * (1.3 + 0.2 * rnd.nextDouble());
                p[2 * i] = cx + r * Math.cos(a);
                p[2 * i + 1] = cx + r * Math.sin(a);
            }
            p[7] = rnd.nextBoolean() ? Math.nextUp(p[7]) : Math.nextDown(p[7]);
            assertEquals(exactIncircle(p), Predicates.incircle(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]), "incircle at " + k);
        }
        // 3-4-5 points on the circle of radius 5: exactly cocircular.
        assertEquals(0, Predicates.incircle(5, 0, 3, 4, -4, 3, 0, -5));
        assertEquals(1, Predicates.incircle(5, 0, 3, 4, -4, 3, 0, -4.999999999999999));
        assertEquals(-1, Predicates.incircle(5, 0, 3, 4, -4, 3, 0, -5.000000000000001));
    }

    @Test
    void diametralCircleFollowsThalesExactly() {
        assertEquals(0, Predicates.inDiametralCircle(0, 0, 4, 0, 2, 2));
        assertEquals(1, Predicates.inDiametralCircle(0, 0, 4, 0, 2, Math.nextDown(2.0)));
        assertEquals(-1, Predicates.inDiametralCircle(0, 0, 4, 0, 2, Math.nextUp(2.0)));
        Random rnd = new Random(13);
        for (int k = 0; k < 5000; k++) {
            double ax = rnd.nextDouble(), ay = rnd.nextDouble(), bx = 3 + rnd.nextDouble(), by = rnd.nextDouble();
            double a = rnd.nextDouble() * 6.283;
            double mx = (ax + bx) / 2, my = (ay + by) / 2, r = Math.hypot(bx - ax, by - ay) / 2;
            double px = mx + r * Math.cos(a), py = Math.nextUp(my + r * Math.sin(a));
            BigDecimal dot = d(px).subtract(d(ax)).multiply(d(px).subtract(d(bx)))
                    .add(d(py).subtract(d(ay)).multiply(d(py).subtract(d(by))));
            assertEquals(-dot.signum(), Predicates.inDiametralCircle(ax, ay, bx, by, px, py), "at " + k);
        }
    }
}
