package org.teddyx.geometry.refine;

import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;

/**
 * Fits a vertex's local quadric to its gathered points (thesis Section III). Each of the n
 * points p_i with summed normal n_i gives three rows: p_i itself with target 0 and weight 1, and
 * p_i + 0.05 n_i and p_i - 0.05 n_i with targets +1 and -1 and weight 0.01; the points off the
 * surface fix its orientation and keep the trivial all-zero quadric out. The thesis writes the
 * weighted least-squares solution as X = (L W L^T)^-1 L W B.
 *
 * <p>We reach the same X by a Householder QR of sqrt(W) L^T instead of forming L W L^T: the
 * product squares the condition number of a 10-column Vandermonde-like system (terms from 1 to
 * x^2), which on a nearly flat patch is large enough to lose most digits. Coordinates are taken
 * relative to the vertex and divided by the mean distance of its points (a change of frame the
 * quadric family is closed under, so the surface is the same), and the 0.05 offset is measured
 * in that unit, which makes the fit independent of the figure's size. A rank-deficient system
 * (e.g. all points on one line) falls back to column-pivoted QR.
 *
 * <p>One instance is a reusable workspace for one thread.
 */
public final class QuadricFit {
    private final double offset;
    private final double offsetRowScale;
    private final LinearSolverDense<DMatrixRMaj> qr = LinearSolverFactory_DDRM.leastSquares(33, 10);
    private final LinearSolverDense<DMatrixRMaj> pivoted = LinearSolverFactory_DDRM.leastSquaresQrPivot(true, false);
    private final DMatrixRMaj a = new DMatrixRMaj(33, 10);
    private final DMatrixRMaj b = new DMatrixRMaj(33, 1);
    private final DMatrixRMaj x = new DMatrixRMaj(10, 1);

    /**
     * @param offset how far off the surface the oriented points lie, in units of the patch size (thesis: 0.05)
     * @param offsetWeight the weight of those points against 1 for the points on it (thesis: 0.01)
     */
    public QuadricFit(double offset, double offsetWeight) {
        if (!(offset > 0) || !(offsetWeight > 0)) {
            throw new IllegalArgumentException("offset and its weight must be positive, got " + offset + ", " + offsetWeight);
        }
        this.offset = offset;
        this.offsetRowScale = Math.sqrt(offsetWeight);
    }

    /** The thesis's parameters: offset 0.05, weight 0.01. */
    public QuadricFit() {
        this(0.05, 0.01);
    }

    /**
     * Fits a quadric to {@code n} points (x, y, z flat in {@code points}; the first is the vertex
     * the patch belongs to, and its frame's centre) with unit normals {@code normals}.
     *
     * @return the quadric, or null when the points do not span a patch (fewer than two distinct)
     */
    public Quadric fit(double[] points, double[] normals, int n) {
        double ox = points[0], oy = points[1], oz = points[2];
        double spread = 0;
        for (int i = 1; i < n; i++) {
            double dx = points[3 * i] - ox, dy = points[3 * i + 1] - oy, dz = points[3 * i + 2] - oz;
            spread += Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        if (n < 2 || !(spread > 0)) {
            return null;
        }
        double scale = spread / (n - 1);
        a.reshape(3 * n, 10);
        b.reshape(3 * n, 1);
        for (int i = 0; i < n; i++) {
            double u = (points[3 * i] - ox) / scale, v = (points[3 * i + 1] - oy) / scale, w = (points[3 * i + 2] - oz) / scale;
            double nx = normals[3 * i], ny = normals[3 * i + 1], nz = normals[3 * i + 2];
            row(3 * i, u, v, w, 1, 0);
            row(3 * i + 1, u + offset * nx, v + offset * ny, w + offset * nz, offsetRowScale, offsetRowScale);
            row(3 * i + 2, u - offset * nx, v - offset * ny, w - offset * nz, offsetRowScale, -offsetRowScale);
        }
        if (!solve(qr, true) && !solve(pivoted, false)) {
            return null;
        }
        double[] coefficients = new double[10];
        for (int k = 0; k < 10; k++) {
            coefficients[k] = x.data[k];
            if (!Double.isFinite(coefficients[k])) {
                return null;
            }
        }
        return new Quadric(ox, oy, oz, scale, coefficients);
    }

    private boolean solve(LinearSolverDense<DMatrixRMaj> solver, boolean needFullRank) {
        if (!solver.setA(solver.modifiesA() ? a.copy() : a)) {
            return false;
        }
        // Householder QR reports a near-singular R through its quality (the smallest |r_ii|
        // against the largest); the pivoted solver copes with rank deficiency itself.
        if (needFullRank && solver.quality() < 1e-12) {
            return false;
        }
        solver.solve(solver.modifiesB() ? b.copy() : b, x);
        return true;
    }

    /** One weighted row: the ten monomials of (u, v, w) times {@code weight}, and its target. */
    private void row(int r, double u, double v, double w, double weight, double target) {
        double[] d = a.data;
        int k = 10 * r;
        d[k] = weight * u * u;
        d[k + 1] = weight * v * v;
        d[k + 2] = weight * w * w;
        d[k + 3] = weight * u * v;
        d[k + 4] = weight * v * w;
        d[k + 5] = weight * u * w;
        d[k + 6] = weight * u;
        d[k + 7] = weight * v;
        d[k + 8] = weight * w;
        d[k + 9] = weight;
        b.data[r] = target;
    }
}
