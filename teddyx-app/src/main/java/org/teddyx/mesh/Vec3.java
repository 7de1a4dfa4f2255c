package org.teddyx.mesh;

/**
 * The few 3-vector operations the geometry, the sculpting and the viewer share, as static methods
 * on doubles and on arrays (a vector at an offset of a flat array, three values per vector),
 * writing into a destination the caller owns: nothing allocates, so they serve the hot loops
 * (after JOML's destination-argument style). Each evaluates its formula in one fixed order, so a
 * result is the same to the last bit wherever it is computed.
 */
public final class Vec3 {
    private Vec3() {}

    /** a . b. */
    public static double dot(double ax, double ay, double az, double bx, double by, double bz) {
        return ax * bx + ay * by + az * bz;
    }

    /** a . b of two three-element arrays. */
    public static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    /** The dot product of the vectors at offsets {@code i} of {@code a} and {@code j} of {@code b}. */
    public static double dot(double[] a, int i, double[] b, int j) {
        return a[i] * b[j] + a[i + 1] * b[j + 1] + a[i + 2] * b[j + 2];
    }

    /** |(x, y, z)|^2. */
    public static double lengthSquared(double x, double y, double z) {
        return x * x + y * y + z * z;
    }

    /** |(x, y, z)|. */
    public static double length(double x, double y, double z) {
        return Math.sqrt(x * x + y * y + z * z);
    }

    /** |a| of a three-element array. */
    public static double length(double[] a) {
        return Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }

    /** The length of the vector at offset {@code i} of {@code a}. */
    public static double length(double[] a, int i) {
        return Math.sqrt(a[i] * a[i] + a[i + 1] * a[i + 1] + a[i + 2] * a[i + 2]);
    }

    /** The distance between the vectors at {@code i} and {@code j} of the flat array {@code a}. */
    public static double distance(double[] a, int i, int j) {
        return length(a[i] - a[j], a[i + 1] - a[j + 1], a[i + 2] - a[j + 2]);
    }

    /** a x b into {@code dest[0..2]}. */
    public static void cross(double ax, double ay, double az, double bx, double by, double bz, double[] dest) {
        dest[0] = ay * bz - az * by;
        dest[1] = az * bx - ax * bz;
        dest[2] = ax * by - ay * bx;
    }

    /** a x b of two three-element arrays into {@code dest} (which may be neither of them). */
    public static void cross(double[] a, double[] b, double[] dest) {
        cross(a[0], a[1], a[2], b[0], b[1], b[2], dest);
    }

    /** (w - p) x (o - p): the cross product of triangle (p, w, o)'s edges from p, into {@code dest}. */
    public static void triangleCross(double px, double py, double pz, double wx, double wy, double wz, double ox, double oy, double oz,
            double[] dest) {
        cross(wx - px, wy - py, wz - pz, ox - px, oy - py, oz - pz, dest);
    }

    /** Divides the vector at offset {@code i} of {@code a} by its length, in place; returns the length it had. */
    public static double normalize(double[] a, int i) {
        double len = length(a, i);
        a[i] /= len;
        a[i + 1] /= len;
        a[i + 2] /= len;
        return len;
    }

    /** {@code a} divided by its length into {@code dest} (which may be {@code a}); returns the length. */
    public static double normalize(double[] a, double[] dest) {
        double len = length(a);
        dest[0] = a[0] / len;
        dest[1] = a[1] / len;
        dest[2] = a[2] / len;
        return len;
    }
}
