package org.teddyx.geometry.extrusion;

import java.util.ArrayDeque;
import java.util.Arrays;
import org.teddyx.mesh.VertexRings;

/**
 * Blends the new part into the figure where it is stitched on: the vertices within a few edge
 * rings of the rim, on the figure's side and the part's, move towards their neighbours' mean a
 * few times, the rim most and the rings further out less, as the cut's rim is rounded
 * ({@code cutting.RimRounding}). The part meets the figure at an angle where it rises out of the
 * hole; clay pulled out of clay has no crease there.
 */
final class JointSmoothing {
    /** How many edge rings on each side of the rim move. */
    static final int RINGS = 4;
    /** Smoothing rounds, each moving a vertex by up to this share of the way to its neighbours' mean. */
    static final int ROUNDS = 12;
    static final double STEP = 0.5;

    private JointSmoothing() {}

    /** Smooths {@code p} (x, y, z per vertex) in place about the rim vertices {@code rim}. */
    static void smooth(double[] p, int[] triangles, int[] rim) {
        int n = p.length / 3;
        int[][] neighbours = VertexRings.of(triangles, n);
        int[] ring = new int[n];
        Arrays.fill(ring, -1);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int v : rim) {
            ring[v] = 0;
            queue.add(v);
        }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            if (ring[v] == RINGS) {
                continue;
            }
            for (int w : neighbours[v]) {
                if (ring[w] < 0) {
                    ring[w] = ring[v] + 1;
                    queue.add(w);
                }
            }
        }
        double[] weight = new double[n];
        for (int v = 0; v < n; v++) {
            weight[v] = ring[v] < 0 || ring[v] == RINGS ? 0 : STEP * (RINGS - ring[v]) / RINGS;
        }
        double[] next = p.clone();
        for (int round = 0; round < ROUNDS; round++) {
            VertexRings.umbrellaStep(p, next, neighbours, weight, 1);
            System.arraycopy(next, 0, p, 0, p.length);
        }
    }
}
