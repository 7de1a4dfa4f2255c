package org.teddyx.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The checker's exact signs against plain BigDecimal arithmetic, on inputs built to be nearly degenerate. */
class ExactSignsTest {
    @Test
    void orient3dMatchesBigDecimalOnNearlyCoplanarPoints() {
        Random random = new Random(42);
        for (int round = 0; round < 4000; round++) {
            double[] p = new double[12];
            for (int i = 0; i < 9; i++) {
                p[i] = random.nextDouble() * Math.pow(10, random.nextInt(5) - 2);
            }
            // d on (or within a few ulps of) the plane of a, b, c.
            double u = random.nextDouble(), v = random.nextDouble();
            for (int k = 0; k < 3; k++) {
                p[9 + k] = p[k] + u * (p[3 + k] - p[k]) + v * (p[6 + k] - p[k]);
                if (round % 3 == 0) {
                    p[9 + k] = Math.nextUp(p[9 + k]);
                }
            }
            assertEquals(bigOrient3d(p), ExactSigns.orient3d(p, 0, 1, 2, 3), "round " + round);
        }
    }

    @Test
    void orient2dMatchesBigDecimalOnNearlyCollinearPoints() {
        Random random = new Random(43);
        for (int round = 0; round < 4000; round++) {
            double ax = random.nextDouble(), ay = random.nextDouble(), bx = random.nextDouble() * 100, by = random.nextDouble();
            double t = random.nextDouble();
            double cx = ax + t * (bx - ax), cy = ay + t * (by - ay);
            if (round % 2 == 0) {
                cy = Math.nextDown(cy);
            }
            BigDecimal det = d(ax).subtract(d(cx)).multiply(d(by).subtract(d(cy)))
                    .subtract(d(ay).subtract(d(cy)).multiply(d(bx).subtract(d(cx))));
            assertEquals(det.signum(), ExactSigns.orient2d(ax, ay, bx, by, cx, cy), "round " + round);
        }
    }

    private static int bigOrient3d(double[] p) {
        BigDecimal[][] r = new BigDecimal[3][3];
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 3; k++) {
                r[i][k] = d(p[3 * i + k]).subtract(d(p[9 + k]));
            }
        }
        BigDecimal det = r[0][0].multiply(r[1][1].multiply(r[2][2]).subtract(r[1][2].multiply(r[2][1])))
                .subtract(r[0][1].multiply(r[1][0].multiply(r[2][2]).subtract(r[1][2].multiply(r[2][0]))))
                .add(r[0][2].multiply(r[1][0].multiply(r[2][1]).subtract(r[1][1].multiply(r[2][0]))));
        return -det.signum(); // +1 when d is on the normal's side of a, b, c
    }

    private static BigDecimal d(double v) {
        return new BigDecimal(v);
    }
}
