package org.teddyx.geometry.smoothing;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class BSplineSmoothingTest {
    private static AxisCurve path(int n) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        return new AxisCurve(p, false);
    }

    @Test
    void curveEndsStayExactlyWhereTheyWereSoTheReachDoesNotShrink() {
        Random random = new Random(3);
        int n = 12;
        double[] xyz = new double[3 * n];
        for (int i = 0; i < xyz.length; i++) {
            xyz[i] = random.nextDouble() * 10;
        }
        double[] out = BSplineSmoothing.smooth(List.of(path(n)), xyz, 25);
        for (int k = 0; k < 3; k++) {
            assertEquals(xyz[k], out[k], 1e-12);
            assertEquals(xyz[3 * (n - 1) + k], out[3 * (n - 1) + k], 1e-12);
        }
    }

    @Test
    void withoutThePhantomPointsTheEndWouldMoveInward() {
        // The check above is not vacuous: a plain B-spline's first knot is (P0 + 4 P1 + P2) / 6.
        double[] g0 = {0, 0, 0}, g1 = {1, 0, 0}, g2 = {2, 0, 0}, out = new double[3];
        UniformCubicBSpline.point(0, g0, g1, g2, new double[] {3, 0, 0}, out);
        assertEquals(1, out[0], 1e-12);
        double[] phantom = new double[3];
        BSplineSmoothing.guide(path(3), -1, new double[] {0, 0, 0, 1, 0, 0, 2, 0, 0}, phantom);
        UniformCubicBSpline.point(0, phantom, g0, g1, g2, out);
        assertEquals(0, out[0], 1e-12);
    }

    @Test
    void evenlySpacedPointsOnALineDoNotMove() {
        int n = 9;
        double[] xyz = new double[3 * n];
        for (int i = 0; i < n; i++) {
            xyz[3 * i] = 2 * i;
            xyz[3 * i + 1] = -i;
            xyz[3 * i + 2] = 0.5 * i + 1;
        }
        assertArrayEquals(xyz, BSplineSmoothing.smooth(List.of(path(n)), xyz, 10), 1e-12);
    }

    @Test
    void anAlternatingHumpShrinksToAThirdEachRound() {
        // Heights 1 + (-1)^i: a hump at every other point. (P[k-1] + 4 P[k] + P[k+1]) / 6 maps the
        // alternation e to (-e + 4e - e) / 6 = e / 3 away from the ends.
        int n = 41;
        double[] xyz = new double[3 * n];
        for (int i = 0; i < n; i++) {
            xyz[3 * i] = i;
            xyz[3 * i + 2] = 1 + (i % 2 == 0 ? 0.5 : -0.5);
        }
        double[] once = BSplineSmoothing.smooth(List.of(path(n)), xyz, 1);
        double[] twice = BSplineSmoothing.smooth(List.of(path(n)), xyz, 2);
        int mid = n / 2;
        assertEquals(0.5 / 3, Math.abs(once[3 * mid + 2] - 1), 1e-12);
        assertEquals(0.5 / 9, Math.abs(twice[3 * mid + 2] - 1), 1e-12);
    }

    @Test
    void junctionsStayPutAndCurvesStayJoined() {
        int[] edges = {0, 1, 1, 2, 2, 3, 0, 4, 4, 5, 0, 6, 6, 7};
        List<AxisCurve> curves = AxisCurves.split(8, edges, new int[0]);
        Random random = new Random(5);
        double[] xyz = new double[24];
        for (int i = 0; i < xyz.length; i++) {
            xyz[i] = random.nextGaussian();
        }
        double[] out = BSplineSmoothing.smooth(curves, xyz, 6);
        for (int p : new int[] {0, 3, 5, 7}) {
            for (int k = 0; k < 3; k++) {
                assertEquals(xyz[3 * p + k], out[3 * p + k], 1e-12, "break point " + p + " moved");
            }
        }
        assertTrue(Math.abs(out[3 * 1 + 2] - xyz[3 * 1 + 2]) > 0, "inner points do move");
    }

    @Test
    void aClosedCurveKeepsItsCentroid() {
        int n = 10;
        double[] xyz = new double[3 * n];
        Random random = new Random(11);
        for (int i = 0; i < xyz.length; i++) {
            xyz[i] = random.nextDouble();
        }
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        double[] out = BSplineSmoothing.smooth(List.of(new AxisCurve(p, true)), xyz, 4);
        for (int k = 0; k < 3; k++) {
            double before = 0, after = 0;
            for (int i = 0; i < n; i++) {
                before += xyz[3 * i + k];
                after += out[3 * i + k];
            }
            assertEquals(before, after, 1e-12);
        }
    }
}
