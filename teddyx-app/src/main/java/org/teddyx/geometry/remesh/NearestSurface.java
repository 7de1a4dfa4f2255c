package org.teddyx.geometry.remesh;

import org.teddyx.mesh.TriangleMesh;

/**
 * The nearest point of a fixed triangle mesh to a query point, over a uniform grid of its
 * triangles: the remesher's projection back onto the figure it started from.
 */
final class NearestSurface {
    /** Each triangle's bounding box, min x, y, z then max x, y, z. */
    private final double[] boxes;
    private final UniformGrid grid;
    private final double[] p;
    private final int[] f;
    /** The measure the grid searches with, made once: a method reference made per query allocated one object each time. */
    private final UniformGrid.Distance measure = this::squaredDistance;
    /** The point being projected. */
    private double qx, qy, qz;
    private final double[] scratch = new double[3];
    private final double[] found = new double[3];

    /**
     * @param cell the grid's cell side at most: about the length of the edges that will be
     *     projected; finer when the mesh's own edges are shorter, so that a query measures a few
     *     triangles rather than every one in a cell of the coarser length
     */
    NearestSurface(TriangleMesh mesh, double cell) {
        this.p = mesh.positions();
        this.f = mesh.triangles();
        double[] boxes = new double[2 * f.length];
        this.boxes = boxes;
        for (int t = 0; t < f.length / 3; t++) {
            for (int k = 0; k < 3; k++) {
                double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
                for (int c = 0; c < 3; c++) {
                    double v = p[3 * f[3 * t + c] + k];
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
                boxes[6 * t + k] = lo;
                boxes[6 * t + 3 + k] = hi;
            }
        }
        this.grid = new UniformGrid(boxes, Math.min(cell, 2 * meanEdge(p, f)));
    }

    /** Moves {@code xyz[at..at + 3)} onto the nearest point of the surface. */
    void project(double[] xyz, int at) {
        project(xyz, at, -1);
    }

    /**
     * Moves {@code xyz[at..at + 3)} onto the nearest point of the surface and returns the
     * triangle it lies on (-1 when the surface has none); {@code hint} is a triangle to measure
     * first, the one this point was projected onto last time, or -1. The hint makes the search
     * cheaper, never its result different ({@link UniformGrid#nearest(double, double, double, UniformGrid.Distance, int)}).
     */
    int project(double[] xyz, int at, int hint) {
        qx = xyz[at];
        qy = xyz[at + 1];
        qz = xyz[at + 2];
        int t = grid.nearest(qx, qy, qz, measure, hint < f.length / 3 ? hint : -1);
        if (t >= 0) {
            closest(t, qx, qy, qz, found);
            xyz[at] = found[0];
            xyz[at + 1] = found[1];
            xyz[at + 2] = found[2];
        }
        return t;
    }

    private double squaredDistance(int t, double bound) {
        // The distance to the triangle's box is a lower bound: most candidates stop here.
        int o = 6 * t;
        double ex = Math.max(boxes[o] - qx, Math.max(0, qx - boxes[o + 3]));
        double ey = Math.max(boxes[o + 1] - qy, Math.max(0, qy - boxes[o + 4]));
        double ez = Math.max(boxes[o + 2] - qz, Math.max(0, qz - boxes[o + 5]));
        double box = ex * ex;
        box += ey * ey;
        box += ez * ez;
        if (box >= bound) {
            return box;
        }
        return closest(t, qx, qy, qz, scratch);
    }

    /**
     * Writes the point of triangle t nearest to (x, y, z) into {@code out} and returns its squared
     * distance. It is {@link TrianglePoints#closest}'s point to the last bit (the same expressions in
     * the same order, the tests compare them), written over scalars: the interior's projection
     * first, else the nearest of the sides a-b, b-c, c-a, a later side only when strictly nearer.
     */
    private double closest(int t, double x, double y, double z, double[] out) {
        int a = 3 * f[3 * t], b = 3 * f[3 * t + 1], c = 3 * f[3 * t + 2];
        double ax = p[a], ay = p[a + 1], az = p[a + 2];
        double ux = p[b] - ax, uy = p[b + 1] - ay, uz = p[b + 2] - az;
        double vx = p[c] - ax, vy = p[c + 1] - ay, vz = p[c + 2] - az;
        double uu = ux * ux + uy * uy + uz * uz, uv = ux * vx + uy * vy + uz * vz, vv = vx * vx + vy * vy + vz * vz;
        double det = uu * vv - uv * uv;
        if (det > 1e-14 * uu * vv) {
            double wx = x - ax, wy = y - ay, wz = z - az;
            double wu = wx * ux + wy * uy + wz * uz, wv = wx * vx + wy * vy + wz * vz;
            double s = (vv * wu - uv * wv) / det, r = (uu * wv - uv * wu) / det;
            if (s >= 0 && r >= 0 && s + r <= 1) {
                double ox = ax + s * ux + r * vx, oy = ay + s * uy + r * vy, oz = az + s * uz + r * vz;
                out[0] = ox;
                out[1] = oy;
                out[2] = oz;
                double dx = ox - x, dy = oy - y, dz = oz - z;
                return dx * dx + dy * dy + dz * dz;
            }
        }
        // As TrianglePoints: a side is taken only when strictly nearer, from an infinite start.
        double best = Double.POSITIVE_INFINITY;
        double ox = out[0], oy = out[1], oz = out[2];
        double d = side(ax, ay, az, ux, uy, uz, x, y, z, out);
        if (d < best) {
            best = d;
            ox = out[0];
            oy = out[1];
            oz = out[2];
        }
        d = side(p[b], p[b + 1], p[b + 2], p[c] - p[b], p[c + 1] - p[b + 1], p[c + 2] - p[b + 2], x, y, z, out);
        if (d < best) {
            best = d;
            ox = out[0];
            oy = out[1];
            oz = out[2];
        }
        d = side(p[c], p[c + 1], p[c + 2], ax - p[c], ay - p[c + 1], az - p[c + 2], x, y, z, out);
        if (d < best) {
            best = d;
            ox = out[0];
            oy = out[1];
            oz = out[2];
        }
        out[0] = ox;
        out[1] = oy;
        out[2] = oz;
        // The distance the caller measured before: from the point found, not from the side's own sum.
        double dx = ox - x, dy = oy - y, dz = oz - z;
        return dx * dx + dy * dy + dz * dz;
    }

    /** {@link Segments#closest} on the side from (fx, fy, fz) along (dx, dy, dz). */
    private static double side(double fx, double fy, double fz, double dx, double dy, double dz,
            double x, double y, double z, double[] out) {
        double len = dx * dx + dy * dy + dz * dz;
        double s = len > 0 ? ((x - fx) * dx + (y - fy) * dy + (z - fz) * dz) / len : 0;
        s = Math.max(0, Math.min(1, s));
        double ox = fx + s * dx, oy = fy + s * dy, oz = fz + s * dz;
        out[0] = ox;
        out[1] = oy;
        out[2] = oz;
        double ex = ox - x, ey = oy - y, ez = oz - z;
        return ex * ex + ey * ey + ez * ez;
    }

    private static double meanEdge(double[] p, int[] f) {
        double sum = 0;
        for (int i = 0; i < f.length; i++) {
            int a = 3 * f[i], b = 3 * f[i % 3 == 2 ? i - 2 : i + 1];
            sum += Math.sqrt(sq(p[a] - p[b]) + sq(p[a + 1] - p[b + 1]) + sq(p[a + 2] - p[b + 2]));
        }
        return f.length == 0 ? 0 : sum / f.length;
    }

    private static double sq(double v) {
        return v * v;
    }
}
