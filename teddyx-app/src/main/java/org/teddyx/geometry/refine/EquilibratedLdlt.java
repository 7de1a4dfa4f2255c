package org.teddyx.geometry.refine;

/**
 * Solves a small symmetric positive definite system M x = r, such as least-squares normal
 * equations, by an LDL^T factorization of the equilibrated matrix S M S (S diagonal, chosen so
 * that S M S has a unit diagonal), and refuses to when the system is too ill-conditioned for that
 * to be accurate, so that the caller can fall back to a QR of the rows.
 *
 * <p>With a unit diagonal every pivot lies in (0, 1], and for normal equations the pivots are the
 * squares of the diagonal of R in a QR of the equilibrated rows. The solution's relative error
 * grows like the unit roundoff over the smallest eigenvalue of S M S, and no pivot is below that
 * eigenvalue: a small pivot proves the rows nearly dependent. The converse is not guaranteed (a
 * matrix can hide a small eigenvalue behind large pivots), but for ten unknowns the smallest
 * pivot follows it closely, and the fits are tested against QR. Equilibration itself costs no
 * accuracy and removes what is mere difference of scale between the unknowns (van der Sluis:
 * the result is within a factor of the size of the best diagonal scaling).
 *
 * <p>One instance is a reusable workspace for one thread; nothing is allocated after construction.
 */
final class EquilibratedLdlt {
    /**
     * An unknown whose diagonal entry is below this fraction of the largest is taken to be
     * missing (e.g. the y terms of a fit whose points all have y = 0), not scaled up: for normal
     * equations it is a column of the rows 1e-8 times shorter than the longest, which for rows of
     * order-one terms holds nothing but rounding.
     */
    static final double NEGLIGIBLE_DIAGONAL = 1e-16;
    /**
     * The smallest pivot accepted. The solution is then good to about 1e-16 / 1e-6, nine or ten
     * digits, and a fit that would be less accurate goes to QR instead.
     */
    static final double SMALLEST_PIVOT = 1e-6;

    private final int n;
    /** The factor: unit L strictly below the diagonal, row-major n x n. */
    private final double[] f;
    /** 1 / the pivots. */
    private final double[] inverse;
    private final double[] scale;
    private final double[] t;
    private double smallestPivot;

    EquilibratedLdlt(int n) {
        this.n = n;
        this.f = new double[n * n];
        this.inverse = new double[n];
        this.scale = new double[n];
        this.t = new double[n];
    }

    /**
     * Solves M x = r for x.
     *
     * @param m the symmetric matrix, row-major n x n (only its lower triangle is read)
     * @return false, leaving {@code x} alone, when a diagonal entry is negligible or a pivot of the
     *         equilibrated matrix is below {@link #SMALLEST_PIVOT}
     */
    boolean solve(double[] m, double[] r, double[] x) {
        smallestPivot = 0;
        double largest = 0;
        for (int i = 0; i < n; i++) {
            largest = Math.max(largest, m[i * n + i]);
        }
        for (int i = 0; i < n; i++) {
            double diagonal = m[i * n + i];
            if (!(diagonal > NEGLIGIBLE_DIAGONAL * largest)) {
                return false;
            }
            scale[i] = 1 / Math.sqrt(diagonal);
        }
        // Row by row: d_j and row j of L from the rows above it, with t_k = L_jk d_k.
        smallestPivot = 1;
        for (int j = 0; j < n; j++) {
            int rj = j * n;
            double sj = scale[j];
            double dj = m[rj + j] * sj * sj;
            for (int k = 0; k < j; k++) {
                int rk = k * n;
                double l = m[rj + k] * sj * scale[k];
                for (int p = 0; p < k; p++) {
                    l -= f[rk + p] * t[p];
                }
                t[k] = l;
                l *= inverse[k];
                f[rj + k] = l;
                dj -= l * t[k];
            }
            smallestPivot = Math.min(smallestPivot, dj);
            if (!(dj >= SMALLEST_PIVOT)) {
                return false;
            }
            inverse[j] = 1 / dj;
        }
        // L y = S r, then D z = y, then L^T w = z, and x = S w.
        for (int i = 0; i < n; i++) {
            double s = r[i] * scale[i];
            int ri = i * n;
            for (int k = 0; k < i; k++) {
                s -= f[ri + k] * t[k];
            }
            t[i] = s;
        }
        for (int i = 0; i < n; i++) {
            t[i] *= inverse[i];
        }
        for (int i = n - 1; i >= 0; i--) {
            double s = t[i];
            for (int k = i + 1; k < n; k++) {
                s -= f[k * n + i] * t[k];
            }
            t[i] = s;
        }
        for (int i = 0; i < n; i++) {
            x[i] = t[i] * scale[i];
        }
        return true;
    }

    /** The smallest pivot the last {@link #solve} met: 0 when it stopped at a negligible diagonal entry. */
    double smallestPivot() {
        return smallestPivot;
    }
}
