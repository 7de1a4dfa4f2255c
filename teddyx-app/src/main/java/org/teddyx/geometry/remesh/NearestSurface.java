package org.teddyx.geometry.remesh;

import org.teddyx.mesh.TriangleMesh;

/**
 * The nearest point of a fixed triangle mesh to a query point, over a uniform grid of its
 * triangles: the remesher's projection back onto the figure it started from.
 */
final class NearestSurface {
    private final double[] p;
    private final int[] f;
    /** Each triangle's bounding box, min x, y, z then max x, y, z. */
    private final double[] boxes;
    private final UniformGrid grid;
    private final double[] q = new double[3];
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
        q[0] = xyz[at];
        q[1] = xyz[at + 1];
        q[2] = xyz[at + 2];
        int t = grid.nearest(q[0], q[1], q[2], this::squaredDistance);
        if (t >= 0) {
            closest(t, q, found);
            xyz[at] = found[0];
            xyz[at + 1] = found[1];
            xyz[at + 2] = found[2];
        }
    }

    private double squaredDistance(int t, double bound) {
        // The distance to the triangle's box is a lower bound: most candidates stop here.
        double box = 0;
        for (int k = 0; k < 3; k++) {
            double d = Math.max(boxes[6 * t + k] - q[k], Math.max(0, q[k] - boxes[6 * t + 3 + k]));
            box += d * d;
        }
        if (box >= bound) {
            return box;
        }
        closest(t, q, scratch);
        double dx = scratch[0] - q[0], dy = scratch[1] - q[1], dz = scratch[2] - q[2];
        return dx * dx + dy * dy + dz * dz;
    }

    /** The point of triangle t nearest to x. */
    private void closest(int t, double[] x, double[] out) {
        TrianglePoints.closest(p, 3 * f[3 * t], 3 * f[3 * t + 1], 3 * f[3 * t + 2], x, out, scratchEdge);
    }

    private final double[] scratchEdge = new double[3];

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
