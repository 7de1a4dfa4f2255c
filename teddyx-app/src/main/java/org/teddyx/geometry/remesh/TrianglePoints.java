package org.teddyx.geometry.remesh;

/** The nearest point of a triangle to a point, for the remeshing's projection and the sculpting's alike. */
public final class TrianglePoints {
    private TrianglePoints() {}

    /**
     * Writes the point of triangle (a, b, c) nearest to {@code x} into {@code out}; the corners are
     * offsets of x, y, z into {@code p}, and {@code scratch} holds three doubles of work. Its
     * projection onto the plane when that falls inside the triangle, otherwise the nearest point
     * of its three sides (the nearest point of a convex set to a point outside it lies on its
     * boundary); a degenerate triangle is its sides.
     */
    public static void closest(double[] p, int a, int b, int c, double[] x, double[] out, double[] scratch) {
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double wx = x[0] - p[a], wy = x[1] - p[a + 1], wz = x[2] - p[a + 2];
        double uu = ux * ux + uy * uy + uz * uz, uv = ux * vx + uy * vy + uz * vz, vv = vx * vx + vy * vy + vz * vz;
        double wu = wx * ux + wy * uy + wz * uz, wv = wx * vx + wy * vy + wz * vz;
        double det = uu * vv - uv * uv;
        if (det > 1e-14 * uu * vv) {
            double s = (vv * wu - uv * wv) / det, r = (uu * wv - uv * wu) / det;
            if (s >= 0 && r >= 0 && s + r <= 1) {
                out[0] = p[a] + s * ux + r * vx;
                out[1] = p[a + 1] + s * uy + r * vy;
                out[2] = p[a + 2] + s * uz + r * vz;
                return;
            }
        }
        double best = Double.POSITIVE_INFINITY;
        for (int e = 0; e < 3; e++) {
            int from = e == 0 ? a : e == 1 ? b : c, to = e == 0 ? b : e == 1 ? c : a;
            double d = Segments.closest(p, from, to, x, scratch);
            if (d < best) {
                best = d;
                out[0] = scratch[0];
                out[1] = scratch[1];
                out[2] = scratch[2];
            }
        }
    }
}
