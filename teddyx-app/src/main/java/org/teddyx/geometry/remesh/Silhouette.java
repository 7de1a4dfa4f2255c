package org.teddyx.geometry.remesh;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.mesh.TriangleMesh;

/**
 * The silhouette of an inflated figure: the stroke itself, the rim where the upper and lower
 * surfaces meet in the drawing plane. The inflation puts every boundary point at exactly z = 0
 * and every other vertex off it, so the rim is the edges whose two ends lie at z = 0.
 */
final class Silhouette {
    private final double[] p;
    private final int[] segments;
    private final boolean[] onRim;
    private final UniformGrid grid;
    private final double[] q = new double[3];
    private final double[] scratch = new double[3];
    /** Made once: a method reference made per query allocated an object each time. */
    private final UniformGrid.Distance measure = this::squaredDistance;

    private Silhouette(double[] p, int[] segments, boolean[] onRim, double cell) {
        this.p = p;
        this.segments = segments;
        this.onRim = onRim;
        double[] boxes = new double[3 * segments.length];
        for (int s = 0; s < segments.length / 2; s++) {
            for (int k = 0; k < 3; k++) {
                double u = p[3 * segments[2 * s] + k], w = p[3 * segments[2 * s + 1] + k];
                boxes[6 * s + k] = Math.min(u, w);
                boxes[6 * s + 3 + k] = Math.max(u, w);
            }
        }
        this.grid = new UniformGrid(boxes, cell);
    }

    /** The rim of {@code mesh}; {@code cell} is the grid's cell side. */
    static Silhouette of(TriangleMesh mesh, double cell) {
        double[] p = mesh.positions();
        boolean[] onRim = new boolean[mesh.vertexCount()];
        for (int v = 0; v < onRim.length; v++) {
            onRim[v] = mesh.z(v) == 0;
        }
        List<Integer> ends = new ArrayList<>();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            for (int c = 0; c < 3; c++) {
                int a = mesh.corner(t, c), b = mesh.corner(t, (c + 1) % 3);
                // Each rim edge once: from the face that runs along it from the lower index.
                if (a < b && onRim[a] && onRim[b]) {
                    ends.add(a);
                    ends.add(b);
                }
            }
        }
        int[] segments = new int[ends.size()];
        for (int i = 0; i < segments.length; i++) {
            segments[i] = ends.get(i);
        }
        return new Silhouette(p, segments, onRim, cell);
    }

    /** Whether vertex {@code v} of the mesh the silhouette was found in lies on it. */
    boolean isRimVertex(int v) {
        return onRim[v];
    }

    /** Whether the mesh has a rim at all. */
    boolean isEmpty() {
        return segments.length == 0;
    }

    /** Moves {@code xyz[at..at + 3)} onto the nearest point of the rim. */
    void project(double[] xyz, int at) {
        q[0] = xyz[at];
        q[1] = xyz[at + 1];
        q[2] = xyz[at + 2];
        int s = grid.nearest(q[0], q[1], q[2], measure);
        if (s >= 0) {
            Segments.closest(p, 3 * segments[2 * s], 3 * segments[2 * s + 1], q, scratch);
            xyz[at] = scratch[0];
            xyz[at + 1] = scratch[1];
            xyz[at + 2] = 0;
        }
    }

    private double squaredDistance(int s, double bound) {
        return Segments.closest(p, 3 * segments[2 * s], 3 * segments[2 * s + 1], q, scratch);
    }
}
