package org.teddyx.mesh;

/**
 * Signs of orientation determinants for the mesh checker, exact: a floating-point value is
 * trusted when it is larger than its worst rounding error (Shewchuk's first error bounds),
 * otherwise the determinant is evaluated again exactly, from error-free differences and products
 * ({@code Math.fma}) summed into a non-overlapping expansion. Written for the tests, independent
 * of the product's own predicates on purpose.
 */
final class ExactSigns {
    private static final double EPS = Math.ulp(1.0) / 2;
    private static final double ORIENT2D_BOUND = (3 + 16 * EPS) * EPS;
    private static final double ORIENT3D_BOUND = (7 + 56 * EPS) * EPS;

    private ExactSigns() {}

    /** Sign of the 2D orientation of a, b, c: +1 counter-clockwise, -1 clockwise, 0 collinear. */
    static int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
        double left = (ax - cx) * (by - cy), right = (ay - cy) * (bx - cx);
        double det = left - right;
        double bound = ORIENT2D_BOUND * (Math.abs(left) + Math.abs(right));
        if (Math.abs(det) > bound) {
            return det > 0 ? 1 : -1;
        }
        double[] terms = new double[32];
        double[] ac = {ax - cx, twoDiffTail(ax, cx, ax - cx)}, acy = {ay - cy, twoDiffTail(ay, cy, ay - cy)};
        double[] bc = {bx - cx, twoDiffTail(bx, cx, bx - cx)}, bcy = {by - cy, twoDiffTail(by, cy, by - cy)};
        int n = 0;
        for (int i = 0; i < 2; i++) {
            for (int j = 0; j < 2; j++) {
                n = product(ac[i], bcy[j], 1, 1, terms, n);
                n = product(acy[i], bc[j], 1, -1, terms, n);
            }
        }
        return signOfSum(terms, n);
    }

    /**
     * Sign of the 3D orientation of point d against triangle a, b, c (points of the flat array
     * {@code p}): +1 when d lies on the side the right-hand normal of a, b, c points to, -1 on the
     * other side, 0 when the four are coplanar.
     */
    static int orient3d(double[] p, int a, int b, int c, int d) {
        double adx = p[3 * a] - p[3 * d], ady = p[3 * a + 1] - p[3 * d + 1], adz = p[3 * a + 2] - p[3 * d + 2];
        double bdx = p[3 * b] - p[3 * d], bdy = p[3 * b + 1] - p[3 * d + 1], bdz = p[3 * b + 2] - p[3 * d + 2];
        double cdx = p[3 * c] - p[3 * d], cdy = p[3 * c + 1] - p[3 * d + 1], cdz = p[3 * c + 2] - p[3 * d + 2];
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
        double permanent = (Math.abs(bdxcdy) + Math.abs(cdxbdy)) * Math.abs(adz)
                + (Math.abs(cdxady) + Math.abs(adxcdy)) * Math.abs(bdz)
                + (Math.abs(adxbdy) + Math.abs(bdxady)) * Math.abs(cdz);
        int sign;
        if (Math.abs(det) > ORIENT3D_BOUND * permanent) {
            sign = det > 0 ? 1 : -1;
        } else {
            sign = exact3d(p, a, b, c, d);
        }
        // det is (a-d) . ((b-d) x (c-d)), which is negative when d is on the normal's side.
        return -sign;
    }

    /** The exact sign of det[a-d; b-d; c-d], from exact differences and products summed exactly. */
    private static int exact3d(double[] p, int a, int b, int c, int d) {
        double[][] rows = {difference(p, a, d), difference(p, b, d), difference(p, c, d)};
        int[][] permutations = {{0, 1, 2, 1}, {1, 2, 0, 1}, {2, 0, 1, 1}, {0, 2, 1, -1}, {2, 1, 0, -1}, {1, 0, 2, -1}};
        double[] terms = new double[6 * 8 * 4];
        int n = 0;
        for (int[] perm : permutations) {
            // rows[r] holds, per coordinate k, the exact difference as hi (2k) + lo (2k + 1).
            for (int i = 0; i < 2; i++) {
                for (int j = 0; j < 2; j++) {
                    for (int k = 0; k < 2; k++) {
                        double x = rows[0][2 * perm[0] + i], y = rows[1][2 * perm[1] + j], z = rows[2][2 * perm[2] + k];
                        n = product(x, y, z, perm[3], terms, n);
                    }
                }
            }
        }
        return signOfSum(terms, n);
    }

    /** Per coordinate, the exact difference p[a] - p[b] as two doubles (hi, lo). */
    private static double[] difference(double[] p, int a, int b) {
        double[] out = new double[6];
        for (int k = 0; k < 3; k++) {
            double x = p[3 * a + k], y = p[3 * b + k];
            double hi = x - y;
            out[2 * k] = hi;
            out[2 * k + 1] = twoDiffTail(x, y, hi);
        }
        return out;
    }

    /** The rounding error of hi = x - y (Knuth's TwoSum, for a difference). */
    private static double twoDiffTail(double x, double y, double hi) {
        double bVirtual = x - hi;
        double aVirtual = hi + bVirtual;
        double bRound = bVirtual - y;
        double aRound = x - aVirtual;
        return aRound + bRound;
    }

    /** Appends sign * x * y * z exactly, as four doubles, to terms. */
    private static int product(double x, double y, double z, int sign, double[] terms, int n) {
        double xy = x * y, xyError = Math.fma(x, y, -xy);
        double a = xy * z, aError = Math.fma(xy, z, -a);
        double b = xyError * z, bError = Math.fma(xyError, z, -b);
        terms[n++] = sign * a;
        terms[n++] = sign * aError;
        terms[n++] = sign * b;
        terms[n++] = sign * bError;
        return n;
    }

    /** The exact sign of the sum of terms[0..n): grown into a non-overlapping expansion (Shewchuk). */
    private static int signOfSum(double[] terms, int n) {
        double[] e = new double[n];
        int size = 0;
        for (int t = 0; t < n; t++) {
            double q = terms[t];
            if (q == 0) {
                continue;
            }
            int kept = 0;
            for (int i = 0; i < size; i++) {
                double sum = q + e[i];
                double bVirtual = sum - q, aVirtual = sum - bVirtual;
                double error = (q - aVirtual) + (e[i] - bVirtual);
                q = sum;
                if (error != 0) {
                    e[kept++] = error;
                }
            }
            size = kept;
            if (q != 0) {
                e[size++] = q;
            }
        }
        // The last component is the largest in magnitude and carries the sign of the whole sum.
        return size == 0 ? 0 : e[size - 1] > 0 ? 1 : -1;
    }
}
