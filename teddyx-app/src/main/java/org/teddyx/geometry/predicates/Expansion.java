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
        int n = AdaptiveStages.sum(e, e.length, f, f.length, h);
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
        double[] h = new double[2 * e.length];
        int n = AdaptiveStages.scale(e, e.length, b, h);
        return n == h.length ? h : java.util.Arrays.copyOf(h, n);
    }


    private static double[] compact(double low, double high) {
        if (low == 0) {
            return high == 0 ? new double[0] : new double[] {high};
        }
        return new double[] {low, high};
    }
}
