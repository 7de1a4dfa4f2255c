package org.teddyx.geometry.remesh;

import org.teddyx.mesh.TriangleMesh;

/**
 * The grading of meshes carried over to a new surface made from them: at a point, a length in
 * proportion to how much finer than its own typical edge the nearest mesh's edges are there (a
 * graded figure's thin tip or limb), where that is under {@link #GRADED} of it; elsewhere
 * nothing (NaN), and the new surface takes its one length. A surface made afresh from figures
 * (a joined figure's, extracted from their distance fields) knows nothing of how their shapes
 * asked to be meshed, and a tip meshed at the body's length folds.
 */
public final class Grading implements SizeField {
    /** Edges under this share of their mesh's median are graded; an even mesh's stay above it. */
    static final double GRADED = 0.75;

    private final double[] p;
    private final double[] ratio;
    private final UniformGrid grid;
    private final double length;
    private double qx, qy, qz;

    private Grading(double[] p, double[] ratio, double length, double cell) {
        this.p = p;
        this.ratio = ratio;
        this.length = length;
        int n = ratio.length;
        double[] boxes = new double[6 * n];
        for (int v = 0; v < n; v++) {
            for (int k = 0; k < 3; k++) {
                boxes[6 * v + k] = boxes[6 * v + 3 + k] = p[3 * v + k];
            }
        }
        this.grid = new UniformGrid(boxes, cell);
    }

    /**
     * The grading of {@code meshes} for a surface remeshed at {@code length}: null when none of
     * them is graded.
     */
    public static Grading of(double length, TriangleMesh... meshes) {
        int total = 0;
        for (TriangleMesh m : meshes) {
            total += m.vertexCount();
        }
        double[] p = new double[3 * total], ratio = new double[total];
        int at = 0;
        boolean any = false;
        double cell = Double.POSITIVE_INFINITY;
        for (TriangleMesh m : meshes) {
            double[] mean = meanEdges(m);
            double[] sorted = mean.clone();
            java.util.Arrays.sort(sorted);
            double median = sorted[sorted.length / 2];
            cell = Math.min(cell, median);
            for (int v = 0; v < m.vertexCount(); v++) {
                System.arraycopy(m.positions(), 3 * v, p, 3 * (at + v), 3);
                double r = mean[v] / median;
                ratio[at + v] = r < GRADED ? r : Double.NaN;
                any |= r < GRADED;
            }
            at += m.vertexCount();
        }
        return any ? new Grading(p, ratio, length, cell) : null;
    }

    /** Each vertex's mean edge length. */
    private static double[] meanEdges(TriangleMesh m) {
        int n = m.vertexCount();
        double[] sum = new double[n];
        int[] count = new int[n];
        int[] t = m.triangles();
        for (int i = 0; i < t.length; i++) {
            int a = t[i], b = t[i % 3 == 2 ? i - 2 : i + 1];
            double l = Math.sqrt(sq(m.x(a) - m.x(b)) + sq(m.y(a) - m.y(b)) + sq(m.z(a) - m.z(b)));
            sum[a] += l;
            sum[b] += l;
            count[a]++;
            count[b]++;
        }
        for (int v = 0; v < n; v++) {
            sum[v] = count[v] > 0 ? sum[v] / count[v] : Double.NaN;
        }
        return sum;
    }

    @Override
    public double at(double x, double y, double z) {
        qx = x;
        qy = y;
        qz = z;
        int v = grid.nearest(x, y, z, this::squared);
        return v < 0 ? Double.NaN : ratio[v] * length;
    }

    private double squared(int v, double bound) {
        return sq(p[3 * v] - qx) + sq(p[3 * v + 1] - qy) + sq(p[3 * v + 2] - qz);
    }

    private static double sq(double v) {
        return v * v;
    }
}
