package org.teddyx.geometry.smoothing;

import java.util.List;

/**
 * The thesis's cure for the "humps" (Section II, Illustrations 21-26): the chordal points of each
 * axis curve guide a uniform cubic B-spline; every point is moved onto the curve it guides, and
 * the moved points guide the next round.
 *
 * <p>Point {@code k} of a curve belongs to the knot where the segment guided by
 * {@code P[k-1], P[k], P[k+1], P[k+2]} starts ({@code t = 0}), where the curve passes closest to
 * it; that point of the curve is {@code (P[k-1] + 4 P[k] + P[k+1]) / 6}.
 *
 * <p>Curve ends: a plain uniform B-spline starts at {@code (P[0] + 4 P[1] + P[2]) / 6}, short of
 * its first point, so each round would pull terminal points inward and shrink the figure's
 * reach, and would tear curves apart at their junctions. Each end is therefore given a phantom
 * guiding point, its first point reflected through its neighbour ({@code 2 P[0] - P[1]}), and
 * with it the curve passes exactly through its end points: terminals and junctions stay put and
 * the curves stay joined. Closed curves wrap around instead.
 */
public final class BSplineSmoothing {
    private BSplineSmoothing() {}

    /**
     * Smooths the points of {@code curves} in {@code xyz} (x, y, z per point, indexed as the
     * curves' points are) for {@code iterations} rounds, and returns the new coordinates; points
     * on no curve are copied unchanged.
     */
    public static double[] smooth(List<AxisCurve> curves, double[] xyz, int iterations) {
        if (iterations < 0) {
            throw new IllegalArgumentException("iterations must be at least 0, got " + iterations);
        }
        double[] current = xyz.clone();
        double[] next = xyz.clone();
        double[][] g = new double[4][3];
        double[] onCurve = new double[3];
        for (int round = 0; round < iterations; round++) {
            for (AxisCurve curve : curves) {
                int n = curve.size();
                int first = curve.closed() ? 0 : 1;
                int last = curve.closed() ? n - 1 : n - 2;
                for (int i = first; i <= last; i++) {
                    guide(curve, i - 1, current, g[0]);
                    guide(curve, i, current, g[1]);
                    guide(curve, i + 1, current, g[2]);
                    guide(curve, i + 2, current, g[3]);
                    UniformCubicBSpline.point(0, g[0], g[1], g[2], g[3], onCurve);
                    System.arraycopy(onCurve, 0, next, 3 * curve.point(i), 3);
                }
            }
            System.arraycopy(next, 0, current, 0, current.length);
        }
        return current;
    }

    /**
     * The {@code i}-th guiding point of {@code curve}: wrapped around on a closed curve, and
     * beyond the ends of an open one the phantom point (the end reflected through its neighbour).
     */
    static void guide(AxisCurve curve, int i, double[] xyz, double[] out) {
        int n = curve.size();
        if (curve.closed()) {
            copy(xyz, curve.point(Math.floorMod(i, n)), out);
        } else if (i < 0) {
            reflect(xyz, curve.point(0), curve.point(1), out);
        } else if (i >= n) {
            reflect(xyz, curve.point(n - 1), curve.point(n - 2), out);
        } else {
            copy(xyz, curve.point(i), out);
        }
    }

    private static void copy(double[] xyz, int p, double[] out) {
        out[0] = xyz[3 * p];
        out[1] = xyz[3 * p + 1];
        out[2] = xyz[3 * p + 2];
    }

    private static void reflect(double[] xyz, int end, int neighbour, double[] out) {
        for (int k = 0; k < 3; k++) {
            out[k] = 2 * xyz[3 * end + k] - xyz[3 * neighbour + k];
        }
    }
}
