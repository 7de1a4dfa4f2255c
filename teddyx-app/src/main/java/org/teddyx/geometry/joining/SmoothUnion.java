package org.teddyx.geometry.joining;

/**
 * The union of two solids given by signed distances (negative inside) with a rounded seam: the
 * polynomial smooth minimum (Quilez, "smooth minimum", 2013), which is the plain minimum wherever
 * the two distances differ by more than the blend radius, and below it by at most a quarter of
 * the radius where they are equal, so the seam gains a fillet about the radius wide.
 */
final class SmoothUnion {
    private SmoothUnion() {}

    /** The blended minimum of {@code a} and {@code b} with radius {@code r} (0: the plain minimum). */
    static double of(double a, double b, double r) {
        if (!(r > 0)) {
            return Math.min(a, b);
        }
        double k = Math.max(r - Math.abs(a - b), 0) / r;
        return Math.min(a, b) - 0.25 * r * k * k;
    }

    /** {@code a[i]} replaced by the blended minimum of {@code a[i]} and {@code b[i]}. */
    static void into(double[] a, double[] b, double r) {
        for (int i = 0; i < a.length; i++) {
            a[i] = of(a[i], b[i], r);
        }
    }
}
