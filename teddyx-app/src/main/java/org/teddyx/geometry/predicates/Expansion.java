package org.teddyx.geometry.predicates;

/**
 * Exact arithmetic on floating-point expansions: a value is the exact sum of non-overlapping
 * doubles, smallest magnitude first (J. R. Shewchuk, "Adaptive Precision Floating-Point
 * Arithmetic and Fast Robust Geometric Predicates", 1997, Sections 2.4 to 2.8). Only the
 * predicates' slow path uses it; every operation returns a new array holding exactly the non-zero
 * components. Sums merge their two operands in one pass (Fast-Expansion-Sum), so a product of
 * expansions costs a sum of scaled copies, not a grow per component.
 */
final class Expansion {
    /** 2^ceil(53 / 2) + 1: splits a double into two halves of 26 bits each (Dekker). */
    private static final double SPLITTER = 0x1p27 + 1;

    private Expansion() {}

    /** The exact difference a - b as an expansion of at most two components. */
    static double[] diff(double a, double b) {
        double x = a - b;
        double bv = a - x;
        double av = x + bv;
        double br = bv - b;
        double ar = a - av;
        return compact(ar + br, x);
    }

    /** The exact product e * f. */
    static double[] mul(double[] e, double[] f) {
        double[] sum = new double[0];
        for (double component : f) {
            sum = add(sum, scale(e, component));
        }
        return sum;
    }

    /**
     * The exact sum e + f: Shewchuk's Fast-Expansion-Sum with zero elimination, merging the
     * components by magnitude and carrying the sum upward (exact for the nonoverlapping
     * expansions every operation here makes, under round-to-nearest-even, which Java's double
     * arithmetic is).
     */
    static double[] add(double[] e, double[] f) {
        if (e.length == 0) {
            return f;
        }
        if (f.length == 0) {
            return e;
        }
        double[] h = new double[e.length + f.length];
        int ei = 0, fi = 0, n = 0;
        double enow = e[0], fnow = f[0], q;
        if ((fnow > enow) == (fnow > -enow)) {
            q = enow;
            ei++;
        } else {
            q = fnow;
            fi++;
        }
        if (ei < e.length && fi < f.length) {
            enow = e[ei];
            fnow = f[fi];
            double x, tail;
            if ((fnow > enow) == (fnow > -enow)) {
                x = enow + q;
                tail = q - (x - enow);
                ei++;
            } else {
                x = fnow + q;
                tail = q - (x - fnow);
                fi++;
            }
            q = x;
            if (tail != 0) {
                h[n++] = tail;
            }
            while (ei < e.length && fi < f.length) {
                enow = e[ei];
                fnow = f[fi];
                double b;
                if ((fnow > enow) == (fnow > -enow)) {
                    b = enow;
                    ei++;
                } else {
                    b = fnow;
                    fi++;
                }
                x = q + b;
                double bv = x - q;
                tail = (q - (x - bv)) + (b - bv);
                q = x;
                if (tail != 0) {
                    h[n++] = tail;
                }
            }
        }
        while (ei < e.length) {
            double b = e[ei++];
            double x = q + b, bv = x - q, tail = (q - (x - bv)) + (b - bv);
            q = x;
            if (tail != 0) {
                h[n++] = tail;
            }
        }
        while (fi < f.length) {
            double b = f[fi++];
            double x = q + b, bv = x - q, tail = (q - (x - bv)) + (b - bv);
            q = x;
            if (tail != 0) {
                h[n++] = tail;
            }
        }
        if (q != 0) {
            h[n++] = q;
        }
        return n == h.length ? h : java.util.Arrays.copyOf(h, n);
    }

    /** The exact difference e - f. */
    static double[] sub(double[] e, double[] f) {
        double[] negated = new double[f.length];
        for (int i = 0; i < f.length; i++) {
            negated[i] = -f[i];
        }
        return add(e, negated);
    }

    /** -1, 0 or +1: the sign of the largest component, which is the sign of the whole sum. */
    static int sign(double[] e) {
        return e.length == 0 ? 0 : (int) Math.signum(e[e.length - 1]);
    }

    /** Shewchuk's Scale-Expansion with zero elimination: e * b. */
    private static double[] scale(double[] e, double b) {
        if (e.length == 0 || b == 0) {
            return new double[0];
        }
        double[] h = new double[2 * e.length];
        int n = 0;
        double q = e[0] * b;
        double tail = productTail(e[0], b, q);
        if (tail != 0) {
            h[n++] = tail;
        }
        for (int i = 1; i < e.length; i++) {
            double product1 = e[i] * b;
            double product0 = productTail(e[i], b, product1);
            // Two-Sum(q, product0)
            double sum = q + product0;
            double bv = sum - q;
            double av = sum - bv;
            tail = (q - av) + (product0 - bv);
            if (tail != 0) {
                h[n++] = tail;
            }
            // Fast-Two-Sum(product1, sum): |product1| >= |sum| here
            q = product1 + sum;
            tail = sum - (q - product1);
            if (tail != 0) {
                h[n++] = tail;
            }
        }
        if (q != 0) {
            h[n++] = q;
        }
        return java.util.Arrays.copyOf(h, n);
    }

    /** The rounding error of {@code x = a * b}, exactly (Dekker's Two-Product). */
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

    private static double[] compact(double low, double high) {
        if (low == 0) {
            return high == 0 ? new double[0] : new double[] {high};
        }
        return new double[] {low, high};
    }
}
