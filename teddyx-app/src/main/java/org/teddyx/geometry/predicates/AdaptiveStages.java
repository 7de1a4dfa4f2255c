package org.teddyx.geometry.predicates;

/**
 * The middle stage of Shewchuk's adaptive predicates (Shewchuk 1997, Section 4.3, stage B): when
 * the floating-point filter cannot decide, the determinant is computed exactly from the rounded
 * coordinate differences, in fixed-size arrays with one merging pass per sum. When the
 * differences themselves were exact (no rounding tail, which Sterbenz's lemma gives for nearby
 * coordinates, the common case) that is the exact answer; otherwise it is trusted when it exceeds
 * Shewchuk's stage-B error bound, and the caller falls back to the fully exact evaluation.
 */
final class AdaptiveStages {
    private static final double EPSILON = 0x1p-53;
    private static final double SPLITTER = 0x1p27 + 1;
    private static final double INCIRCLE_BOUND_B = (4 + 48 * EPSILON) * EPSILON;
    /** Returned when this stage cannot decide. */
    static final int UNDECIDED = 2;

    private AdaptiveStages() {}

    /** The sign of the orientation determinant when the differences are exact, else {@link #UNDECIDED}. */
    static int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
        double acx = ax - cx, bcx = bx - cx, acy = ay - cy, bcy = by - cy;
        if (tail(ax, cx, acx) != 0 || tail(bx, cx, bcx) != 0 || tail(ay, cy, acy) != 0 || tail(by, cy, bcy) != 0) {
            return UNDECIDED;
        }
        double[] h = new double[4];
        int n = twoTwoDiff(acx * bcy, productTail(acx, bcy, acx * bcy), acy * bcx, productTail(acy, bcx, acy * bcx), h);
        return sign(h, n);
    }

    /**
     * The sign of the in-circle determinant from the rounded differences: exact when they are,
     * else trusted above the stage-B bound; {@link #UNDECIDED} otherwise.
     */
    static int incircle(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy, double permanent) {
        double adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
        double ady = ay - dy, bdy = by - dy, cdy = cy - dy;
        boolean exact = tail(ax, dx, adx) == 0 && tail(bx, dx, bdx) == 0 && tail(cx, dx, cdx) == 0
                && tail(ay, dy, ady) == 0 && tail(by, dy, bdy) == 0 && tail(cy, dy, cdy) == 0;
        double[] bc = new double[4], ca = new double[4], ab = new double[4];
        int bcn = twoTwoDiff(bdx * cdy, productTail(bdx, cdy, bdx * cdy), cdx * bdy, productTail(cdx, bdy, cdx * bdy), bc);
        int can = twoTwoDiff(cdx * ady, productTail(cdx, ady, cdx * ady), adx * cdy, productTail(adx, cdy, adx * cdy), ca);
        int abn = twoTwoDiff(adx * bdy, productTail(adx, bdy, adx * bdy), bdx * ady, productTail(bdx, ady, bdx * ady), ab);
        double[] a8 = new double[8], a16 = new double[16], b16 = new double[16];
        double[] adet = new double[32], bdet = new double[32], cdet = new double[32];
        int an = lifted(bc, bcn, adx, ady, a8, a16, b16, adet);
        int bn = lifted(ca, can, bdx, bdy, a8, a16, b16, bdet);
        int cn = lifted(ab, abn, cdx, cdy, a8, a16, b16, cdet);
        double[] abdet = new double[64], fin = new double[96];
        int abm = sum(adet, an, bdet, bn, abdet);
        int fn = sum(abdet, abm, cdet, cn, fin);
        if (exact) {
            return sign(fin, fn);
        }
        double det = 0;
        for (int i = 0; i < fn; i++) {
            det += fin[i];
        }
        double bound = INCIRCLE_BOUND_B * permanent;
        if (det >= bound || -det >= bound) {
            return det > 0 ? 1 : -1;
        }
        return UNDECIDED;
    }

    /** (x^2 + y^2) * e into out, with the three work arrays; returns out's length. */
    private static int lifted(double[] e, int en, double x, double y, double[] w8, double[] w16a, double[] w16b, double[] out) {
        int n = scale(e, en, x, w8);
        int xx = scale(w8, n, x, w16a);
        n = scale(e, en, y, w8);
        int yy = scale(w8, n, y, w16b);
        return sum(w16a, xx, w16b, yy, out);
    }

    /** Shewchuk's Scale-Expansion with zero elimination: e * b into h; returns h's length. */
    static int scale(double[] e, int en, double b, double[] h) {
        if (en == 0 || b == 0) {
            return 0;
        }
        int n = 0;
        double q = e[0] * b;
        double t = productTail(e[0], b, q);
        if (t != 0) {
            h[n++] = t;
        }
        for (int i = 1; i < en; i++) {
            double p1 = e[i] * b;
            double p0 = productTail(e[i], b, p1);
            double s = q + p0;
            double bv = s - q;
            t = (q - (s - bv)) + (p0 - bv);
            if (t != 0) {
                h[n++] = t;
            }
            q = p1 + s;
            t = s - (q - p1);
            if (t != 0) {
                h[n++] = t;
            }
        }
        if (q != 0) {
            h[n++] = q;
        }
        return n;
    }

    /** Shewchuk's Fast-Expansion-Sum with zero elimination: e + f into h; returns h's length. */
    static int sum(double[] e, int en, double[] f, int fn, double[] h) {
        if (en == 0) {
            System.arraycopy(f, 0, h, 0, fn);
            return fn;
        }
        if (fn == 0) {
            System.arraycopy(e, 0, h, 0, en);
            return en;
        }
        int ei = 0, fi = 0, n = 0;
        double q;
        if ((f[0] > e[0]) == (f[0] > -e[0])) {
            q = e[ei++];
        } else {
            q = f[fi++];
        }
        if (ei < en && fi < fn) {
            double x, t;
            if ((f[fi] > e[ei]) == (f[fi] > -e[ei])) {
                x = e[ei] + q;
                t = q - (x - e[ei]);
                ei++;
            } else {
                x = f[fi] + q;
                t = q - (x - f[fi]);
                fi++;
            }
            q = x;
            if (t != 0) {
                h[n++] = t;
            }
            while (ei < en && fi < fn) {
                double b = (f[fi] > e[ei]) == (f[fi] > -e[ei]) ? e[ei++] : f[fi++];
                x = q + b;
                double bv = x - q;
                t = (q - (x - bv)) + (b - bv);
                q = x;
                if (t != 0) {
                    h[n++] = t;
                }
            }
        }
        while (ei < en) {
            double b = e[ei++];
            double x = q + b, bv = x - q, t = (q - (x - bv)) + (b - bv);
            q = x;
            if (t != 0) {
                h[n++] = t;
            }
        }
        while (fi < fn) {
            double b = f[fi++];
            double x = q + b, bv = x - q, t = (q - (x - bv)) + (b - bv);
            q = x;
            if (t != 0) {
                h[n++] = t;
            }
        }
        if (q != 0) {
            h[n++] = q;
        }
        return n;
    }

    /** (a1 + a0) - (b1 + b0) exactly, each a product and its tail, into h (zero-eliminated); returns its length. */
    private static int twoTwoDiff(double a1, double a0, double b1, double b0, double[] h) {
        double[] e = new double[2], f = new double[2];
        return sum(e, expansion(a1, a0, e), f, expansion(-b1, -b0, f), h);
    }

    /** The two-component value high + low (|low| below high's ulp) as a zero-free expansion, smallest first. */
    private static int expansion(double high, double low, double[] out) {
        int n = 0;
        if (low != 0) {
            out[n++] = low;
        }
        if (high != 0) {
            out[n++] = high;
        }
        return n;
    }

    /** The rounding error of x = a - b, exactly (Two-Diff). */
    private static double tail(double a, double b, double x) {
        double bv = a - x;
        double av = x + bv;
        return (a - av) + (bv - b);
    }

    /** The rounding error of x = a * b, exactly (Dekker's Two-Product). */
    private static double productTail(double a, double b, double x) {
        double c = SPLITTER * a;
        double ahi = c - (c - a);
        double alo = a - ahi;
        c = SPLITTER * b;
        double bhi = c - (c - b);
        double blo = b - bhi;
        double err1 = x - ahi * bhi;
        double err2 = err1 - alo * bhi;
        double err3 = err2 - ahi * blo;
        return alo * blo - err3;
    }

    private static int sign(double[] h, int n) {
        return n == 0 ? 0 : h[n - 1] > 0 ? 1 : -1;
    }
}
