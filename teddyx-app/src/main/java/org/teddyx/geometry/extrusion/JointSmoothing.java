package org.teddyx.geometry.extrusion;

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
        boolean[] seed = new boolean[n];
        for (int v : rim) {
            seed[v] = true;
        }
        VertexRings.smoothNear(p, VertexRings.of(triangles, n), seed, RINGS, STEP, ROUNDS);
    }
}
