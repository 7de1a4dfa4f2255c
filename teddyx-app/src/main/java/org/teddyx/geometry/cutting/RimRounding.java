package org.teddyx.geometry.cutting;

import org.teddyx.mesh.VertexRings;

/**
 * Rounds the crease where a cut face meets the figure: the vertices within a few edge rings of
 * the rim are moved towards the mean of their neighbours a few times, the rim fully and the
 * rings further out less, the rest of the figure not at all. A cut face meets the figure at about
 * a right angle; Teddy leaves that edge sharp, but a clay figure's cut is rounded where a finger
 * would have smoothed it.
 */
final class RimRounding {
    /** How many edge rings on each side of the rim move. */
    static final int RINGS = 3;
    /** Smoothing rounds, each moving a vertex by this share of the way to its neighbours' mean. */
    static final int ROUNDS = 12;
    static final double STEP = 0.5;

    private RimRounding() {}

    /** Rounds {@code p} (x, y, z per vertex) in place about the rim vertices {@code rim}. */
    static void round(double[] p, int[] triangles, boolean[] rim) {
        VertexRings.smoothNear(p, VertexRings.of(triangles, rim.length), rim, RINGS, STEP, ROUNDS);
    }
}
