package org.teddyx.geometry.smoothing;

/**
 * The uniform cubic B-spline segment of the thesis (Section II, after [8]): a point of the curve
 * is {@code T x M x G}, with {@code T = [t^3 t^2 t 1]}, {@code M} the basis matrix below and
 * {@code G} the 4x3 geometry matrix of four consecutive guiding points.
 *
 * <p>The thesis's text shows the first three rows of {@code M} legibly; its fourth row is the
 * standard one, {@code [1/6 2/3 1/6 0]}, the only row for which the basis sums to one (so a
 * curve does not drift away from its points) and the segments join with continuous second
 * derivatives.
 */
public final class UniformCubicBSpline {
    /** The basis matrix M, row by row: the coefficients of t^3, t^2, t and 1. */
    static final double[][] BASIS = {
        {-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6},
        {3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
        {-3.0 / 6, 0, 3.0 / 6, 0},
        {1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
    };

    private UniformCubicBSpline() {}

    /** The four blending weights {@code T x M} at parameter {@code t} in [0, 1], written into {@code out}. */
    public static void weights(double t, double[] out) {
        double[] powers = {t * t * t, t * t, t, 1};
        for (int column = 0; column < 4; column++) {
            double w = 0;
            for (int row = 0; row < 4; row++) {
                w += powers[row] * BASIS[row][column];
            }
            out[column] = w;
        }
    }

    /**
     * The point at {@code t} of the segment guided by {@code g0..g3} (each x, y, z), written into
     * {@code out}.
     */
    public static void point(double t, double[] g0, double[] g1, double[] g2, double[] g3, double[] out) {
        double[] w = new double[4];
        weights(t, w);
        for (int k = 0; k < 3; k++) {
            out[k] = w[0] * g0[k] + w[1] * g1[k] + w[2] * g2[k] + w[3] * g3[k];
        }
    }
}
