package org.teddyx.geometry.smoothing;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class UniformCubicBSplineTest {
    @Test
    void weightsArePositiveAndSumToOneEverywhere() {
        double[] w = new double[4];
        for (int i = 0; i <= 100; i++) {
            UniformCubicBSpline.weights(i / 100.0, w);
            double sum = 0;
            for (double x : w) {
                sum += x;
                assertEquals(true, x >= 0, "negative weight at t=" + i / 100.0);
            }
            assertEquals(1, sum, 1e-15, "weights at t=" + i / 100.0);
        }
    }

    @Test
    void atTheKnotTheCurveIsOneSixthFourSixthsOneSixth() {
        double[] w = new double[4];
        UniformCubicBSpline.weights(0, w);
        assertEquals(1.0 / 6, w[0], 1e-15);
        assertEquals(4.0 / 6, w[1], 1e-15);
        assertEquals(1.0 / 6, w[2], 1e-15);
        assertEquals(0, w[3], 1e-15);
    }

    @Test
    void consecutiveSegmentsJoinWithContinuousPositionSlopeAndCurvature() {
        // Segment i is guided by P[i..i+3]; its end (t = 1) must meet segment i+1's start (t = 0)
        // to the second derivative, the defining property of a cubic B-spline.
        double[] px = {0, 1, 3, 2, 5, 4};
        for (int i = 0; i + 4 < px.length; i++) {
            double[] end = derivatives(1, px[i], px[i + 1], px[i + 2], px[i + 3]);
            double[] start = derivatives(0, px[i + 1], px[i + 2], px[i + 3], px[i + 4]);
            for (int d = 0; d < 3; d++) {
                assertEquals(end[d], start[d], 1e-12, "derivative " + d + " at the joint after segment " + i);
            }
        }
    }

    @Test
    void pointMatchesTheMatrixProductOnAllThreeCoordinates() {
        double[] g0 = {0, 0, 1}, g1 = {1, 2, 3}, g2 = {4, 1, 0}, g3 = {6, 5, 2};
        double[] out = new double[3];
        double t = 0.3;
        UniformCubicBSpline.point(t, g0, g1, g2, g3, out);
        // The standard closed form of the uniform cubic B-spline blending functions.
        double u = 1 - t;
        double b0 = u * u * u / 6, b1 = (3 * t * t * t - 6 * t * t + 4) / 6, b2 = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6,
                b3 = t * t * t / 6;
        for (int k = 0; k < 3; k++) {
            assertEquals(b0 * g0[k] + b1 * g1[k] + b2 * g2[k] + b3 * g3[k], out[k], 1e-12);
        }
    }

    /** Value, first and second derivative of T x M x G in one coordinate, from the basis matrix. */
    private static double[] derivatives(double t, double g0, double g1, double g2, double g3) {
        double[][] m = UniformCubicBSpline.BASIS;
        double[] g = {g0, g1, g2, g3};
        double[] coefficient = new double[4];
        for (int row = 0; row < 4; row++) {
            for (int col = 0; col < 4; col++) {
                coefficient[row] += m[row][col] * g[col];
            }
        }
        double a = coefficient[0], b = coefficient[1], c = coefficient[2], d = coefficient[3];
        return new double[] {a * t * t * t + b * t * t + c * t + d, 3 * a * t * t + 2 * b * t + c, 6 * a * t + 2 * b};
    }
}
