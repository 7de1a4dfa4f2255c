package org.teddyx.geometry.refine;

/**
 * The thesis's normal equations for a quadric fit, L W L^T and L W B (Section III), built from
 * the points' moments rather than from the rows of L. An entry of L W L^T is the weighted sum over
 * the points of the product of two of the ten monomials (x^2 times xy is x^3 y), and those
 * products are only the 35 monomials of degree up to four, so a row adds to 35 sums instead of
 * to the 55 entries of a symmetric 10 x 10 matrix, each from one multiplication. L W B needs only
 * the monomials themselves, weighted by the targets.
 *
 * <p>Moments are kept in the order of {@link #EXPONENTS}: by degree, then by falling powers of x,
 * then of y. One instance is a reusable workspace for one thread.
 */
final class QuadricMoments {
    /** The exponents of x, y, z of A..J: x^2, y^2, z^2, xy, yz, xz, x, y, z, 1. */
    static final int[][] BASIS = {
        {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
    /** The 35 monomials of degree up to four, in the order {@link #add} sums them. */
    static final int[][] EXPONENTS = exponents();
    /** For entry (i, j) of L W L^T, at 10 i + j, the moment it is. */
    private static final int[] ENTRY = entries();

    private final double[] moments = new double[35];
    private final double[] targets = new double[10];

    /** Starts a new fit. */
    void clear() {
        java.util.Arrays.fill(moments, 0);
        java.util.Arrays.fill(targets, 0);
    }

    /** Adds the point (x, y, z) with weight {@code w} and target {@code b}. */
    void add(double x, double y, double z, double w, double b) {
        double[] s = moments;
        double wx = w * x, wy = w * y, wz = w * z;
        double wxx = wx * x, wxy = wx * y, wxz = wx * z, wyy = wy * y, wyz = wy * z, wzz = wz * z;
        double wxxx = wxx * x, wxxy = wxx * y, wxxz = wxx * z, wxyy = wxy * y, wxyz = wxy * z;
        double wxzz = wxz * z, wyyy = wyy * y, wyyz = wyy * z, wyzz = wyz * z, wzzz = wzz * z;
        s[0] += w;
        s[1] += wx;
        s[2] += wy;
        s[3] += wz;
        s[4] += wxx;
        s[5] += wxy;
        s[6] += wxz;
        s[7] += wyy;
        s[8] += wyz;
        s[9] += wzz;
        s[10] += wxxx;
        s[11] += wxxy;
        s[12] += wxxz;
        s[13] += wxyy;
        s[14] += wxyz;
        s[15] += wxzz;
        s[16] += wyyy;
        s[17] += wyyz;
        s[18] += wyzz;
        s[19] += wzzz;
        s[20] += wxxx * x;
        s[21] += wxxx * y;
        s[22] += wxxx * z;
        s[23] += wxxy * y;
        s[24] += wxxy * z;
        s[25] += wxxz * z;
        s[26] += wxyy * y;
        s[27] += wxyy * z;
        s[28] += wxyz * z;
        s[29] += wxzz * z;
        s[30] += wyyy * y;
        s[31] += wyyy * z;
        s[32] += wyyz * z;
        s[33] += wyzz * z;
        s[34] += wzzz * z;
        if (b != 0) {
            double[] t = targets;
            double bx = b * wx, by = b * wy, bz = b * wz;
            t[0] += bx * x;
            t[1] += by * y;
            t[2] += bz * z;
            t[3] += bx * y;
            t[4] += by * z;
            t[5] += bx * z;
            t[6] += bx;
            t[7] += by;
            t[8] += bz;
            t[9] += b * w;
        }
    }

    /** Writes L W L^T (10 x 10, row-major) into {@code m} and L W B into {@code rhs}. */
    void normalEquations(double[] m, double[] rhs) {
        for (int k = 0; k < 100; k++) {
            m[k] = moments[ENTRY[k]];
        }
        System.arraycopy(targets, 0, rhs, 0, 10);
    }

    private static int[][] exponents() {
        int[][] e = new int[35][];
        int k = 0;
        for (int degree = 0; degree <= 4; degree++) {
            for (int a = degree; a >= 0; a--) {
                for (int b = degree - a; b >= 0; b--) {
                    e[k++] = new int[] {a, b, degree - a - b};
                }
            }
        }
        return e;
    }

    private static int[] entries() {
        int[] entry = new int[100];
        for (int i = 0; i < 10; i++) {
            for (int j = 0; j < 10; j++) {
                entry[10 * i + j] = index(BASIS[i][0] + BASIS[j][0], BASIS[i][1] + BASIS[j][1], BASIS[i][2] + BASIS[j][2]);
            }
        }
        return entry;
    }

    private static int index(int a, int b, int c) {
        for (int k = 0; k < EXPONENTS.length; k++) {
            if (EXPONENTS[k][0] == a && EXPONENTS[k][1] == b && EXPONENTS[k][2] == c) {
                return k;
            }
        }
        throw new AssertionError("no moment x^" + a + " y^" + b + " z^" + c);
    }
}
