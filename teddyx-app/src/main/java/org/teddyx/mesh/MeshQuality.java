package org.teddyx.mesh;

/**
 * Measures of a triangle mesh's shape: per-triangle minimum angle and aspect ratio, and the
 * enclosed volume.
 */
public final class MeshQuality {
    private MeshQuality() {}

    /** The smallest angle of each triangle, in degrees (60 for an equilateral one, 0 for a degenerate one). */
    public static double[] minimumAngles(TriangleMesh mesh) {
        double[] out = new double[mesh.triangleCount()];
        double[] len = new double[3];
        for (int t = 0; t < out.length; t++) {
            sides(mesh, t, len);
            double a = len[0], b = len[1], c = len[2];
            // The smallest angle faces the shortest side; the law of cosines, clamped against rounding.
            double min = Math.min(a, Math.min(b, c));
            double p, q;
            if (min == a) {
                p = b;
                q = c;
            } else if (min == b) {
                p = a;
                q = c;
            } else {
                p = a;
                q = b;
            }
            double cos = p == 0 || q == 0 ? 1 : (p * p + q * q - min * min) / (2 * p * q);
            out[t] = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
        }
        return out;
    }

    /**
     * The aspect ratio of each triangle: circumradius over twice the inradius, 1 for an
     * equilateral triangle and growing without bound as it degenerates (infinite when flat).
     */
    public static double[] aspectRatios(TriangleMesh mesh) {
        double[] out = new double[mesh.triangleCount()];
        double[] len = new double[3];
        for (int t = 0; t < out.length; t++) {
            sides(mesh, t, len);
            double a = len[0], b = len[1], c = len[2];
            // R / 2r = abc / (8 (s - a)(s - b)(s - c)), with s the half perimeter.
            double s = 0.5 * (a + b + c);
            double d = 8 * (s - a) * (s - b) * (s - c);
            out[t] = d > 0 ? a * b * c / d : Double.POSITIVE_INFINITY;
        }
        return out;
    }

    /** The signed volume enclosed by a closed, outward-oriented mesh (divergence theorem). */
    public static double volume(TriangleMesh mesh) {
        double sum = 0;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
            double ax = mesh.x(a), ay = mesh.y(a), az = mesh.z(a);
            double bx = mesh.x(b), by = mesh.y(b), bz = mesh.z(b);
            double cx = mesh.x(c), cy = mesh.y(c), cz = mesh.z(c);
            sum += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
        }
        return sum / 6;
    }

    private static void sides(TriangleMesh mesh, int t, double[] out) {
        for (int k = 0; k < 3; k++) {
            int u = mesh.corner(t, (k + 1) % 3), w = mesh.corner(t, (k + 2) % 3);
            double dx = mesh.x(u) - mesh.x(w), dy = mesh.y(u) - mesh.y(w), dz = mesh.z(u) - mesh.z(w);
            out[k] = Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
    }
}
