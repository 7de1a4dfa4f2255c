package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class NormalFrameTest {

    @Test
    void theFrameIsOrthonormalWithItsThirdAxisAlongTheNormal() {
        Random rnd = new Random(4);
        NormalFrame f = new NormalFrame();
        double[][] normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {1e-9, 0, -1}};
        for (int trial = 0; trial < 1000 + normals.length; trial++) {
            double[] n = trial < normals.length
                    ? normals[trial] : unit(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian());
            f.set(n[0], n[1], n[2]);
            // The axes are R's rows, read off as the frame coordinates of the unit vectors.
            double[][] axes = {
                {f.u(1, 0, 0), f.u(0, 1, 0), f.u(0, 0, 1)},
                {f.v(1, 0, 0), f.v(0, 1, 0), f.v(0, 0, 1)},
                {f.w(1, 0, 0), f.w(0, 1, 0), f.w(0, 0, 1)}};
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    assertEquals(a == b ? 1 : 0, dot(axes[a], axes[b]), 1e-14, "trial " + trial + ", axes " + a + ", " + b);
                }
                assertEquals(n[a], axes[2][a], 1e-15, "trial " + trial);
            }
        }
    }

    @Test
    void aQuadricTurnedBackHasTheSameValueEverywhere() {
        Random rnd = new Random(5);
        NormalFrame f = new NormalFrame();
        for (int trial = 0; trial < 100; trial++) {
            double[] n = unit(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian());
            f.set(n[0], n[1], n[2]);
            double[] turned = new double[10];
            for (int k = 0; k < 10; k++) {
                turned[k] = rnd.nextGaussian();
            }
            double[] back = turned.clone();
            f.unturn(back);
            for (int probe = 0; probe < 10; probe++) {
                double x = rnd.nextGaussian(), y = rnd.nextGaussian(), z = rnd.nextGaussian();
                double expected = value(turned, f.u(x, y, z), f.v(x, y, z), f.w(x, y, z));
                assertEquals(expected, value(back, x, y, z), 1e-12 * (1 + Math.abs(expected)), "trial " + trial);
            }
        }
    }

    private static double value(double[] c, double x, double y, double z) {
        return c[0] * x * x + c[1] * y * y + c[2] * z * z + c[3] * x * y + c[4] * y * z + c[5] * x * z + c[6] * x
                + c[7] * y + c[8] * z + c[9];
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] unit(double x, double y, double z) {
        double l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / l, y / l, z / l};
    }
}
