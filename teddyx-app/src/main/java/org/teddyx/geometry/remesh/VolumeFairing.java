package org.teddyx.geometry.remesh;

import java.util.Arrays;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.Vec3;

/**
 * Light fairing that keeps the figure's volume and silhouette: Taubin's lambda/mu smoothing
 * (Taubin 1995, "A signal processing approach to fair surface design": a shrinking step with the
 * uniform Laplacian, then an inflating one, which damps the short waves of ribs and ripples while
 * leaving the long ones of the shape), the rim held still and the rings next to it eased in
 * ({@link #RIM_RINGS}), then every other vertex moved along its normal by the one distance that
 * gives back the volume the figure had.
 */
final class VolumeFairing {
    static final double LAMBDA = 0.5;
    static final double MU = -0.53;

    private VolumeFairing() {}

    /** {@code steps} lambda/mu pairs on the vertices not on {@code rim}, then the volume set back to {@code volume}. */
    static void fair(HalfEdgeMesh mesh, boolean[] rim, int steps, double volume) {
        if (steps == 0) {
            return;
        }
        double[] taper = rimTaper(mesh, rim, RIM_RINGS);
        // The connectivity stays while the vertices move: each free vertex's one-ring is listed
        // once, in the order its ring is walked, and the steps go back and forth between two
        // copies of the positions instead of two new ones a step (the same sums, in the same order).
        int slots = mesh.vertexSlots();
        int[] start = new int[slots + 1];
        int[] ring = new int[Math.max(16, mesh.halfEdgeSlots() / 2 * 2)];
        int n = 0;
        for (int v = 0; v < slots; v++) {
            start[v] = n;
            if (mesh.isVertexDeleted(v) || rim[v]) {
                continue;
            }
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                if (n == ring.length) {
                    ring = Arrays.copyOf(ring, 2 * n);
                }
                ring[n++] = mesh.target(h);
                h = mesh.rotate(h);
            } while (h != h0);
        }
        start[slots] = n;
        double[] p = mesh.copyPositions();
        double[] out = p.clone();
        for (int s = 0; s < steps; s++) {
            laplacianStep(start, ring, LAMBDA, taper, p, out);
            laplacianStep(start, ring, MU, taper, out, p);
        }
        mesh.setPositions(p);
        restoreVolume(mesh, rim, taper, volume);
    }

    /**
     * One uniform-Laplacian step from {@code p} into {@code out}, which holds the same positions
     * as {@code p} at every vertex that does not move (the rim, deleted slots).
     */
    private static void laplacianStep(int[] start, int[] ring, double lambda, double[] taper, double[] p, double[] out) {
        for (int v = 0; v + 1 < start.length; v++) {
            int from = start[v], to = start[v + 1];
            if (from == to) {
                continue;
            }
            double sx = 0, sy = 0, sz = 0;
            for (int i = from; i < to; i++) {
                int w = ring[i];
                sx += p[3 * w];
                sy += p[3 * w + 1];
                sz += p[3 * w + 2];
            }
            int n = to - from;
            double factor = lambda * taper[v];
            out[3 * v] = p[3 * v] + factor * (sx / n - p[3 * v]);
            out[3 * v + 1] = p[3 * v + 1] + factor * (sy / n - p[3 * v + 1]);
            out[3 * v + 2] = p[3 * v + 2] + factor * (sz / n - p[3 * v + 2]);
        }
    }

    /**
     * Rings of vertices from the rim over which the smoothing and the volume's offset grow from
     * nothing to their full strength. The rim is held on the stroke, where the upper half meets
     * its mirror with a vertical tangent; a full-strength Laplacian on the rings next to it pulls
     * them down and in towards the held rim, so the two halves meet at a crease (a dihedral angle
     * across the rim edges of 25 degrees on the teddy bear, against 17 without the fairing), and a
     * full offset would push them past it into a lip.
     */
    static final int RIM_RINGS = 2;

    /** Each vertex's weight: 0 on the rim, k / {@code rings} on the k-th ring of vertices from it, 1 beyond. */
    static double[] rimTaper(HalfEdgeMesh mesh, boolean[] rim, int rings) {
        int slots = mesh.vertexSlots();
        int[] ring = new int[slots];
        Arrays.fill(ring, Integer.MAX_VALUE);
        int[] queue = new int[slots];
        int head = 0, tail = 0;
        for (int v = 0; v < slots; v++) {
            if (!mesh.isVertexDeleted(v) && rim[v]) {
                ring[v] = 0;
                queue[tail++] = v;
            }
        }
        while (head < tail) {
            int v = queue[head++];
            if (ring[v] >= rings) {
                continue;
            }
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                int w = mesh.target(h);
                if (ring[w] == Integer.MAX_VALUE) {
                    ring[w] = ring[v] + 1;
                    queue[tail++] = w;
                }
                h = mesh.rotate(h);
            } while (h != h0);
        }
        double[] weight = new double[slots];
        for (int v = 0; v < slots; v++) {
            weight[v] = Math.min(1.0, ring[v] / (double) rings);
        }
        return weight;
    }

    /**
     * Moves the free vertices along their area-weighted normals by w (V0 - V) / A, A the area
     * around them weighted by w ({@link #rimTaper}): to first order the volume gained is that
     * distance times the area swept.
     */
    private static void restoreVolume(HalfEdgeMesh mesh, boolean[] rim, double[] weight, double volume) {
        int slots = mesh.vertexSlots();
        double[] p = mesh.copyPositions();
        double[] normal = new double[3 * slots];
        double[] cross = new double[3];
        double now = 0, weightedArea = 0;
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            mesh.faceCross(f, p, cross);
            int h = mesh.faceHalfEdge(f);
            int a = mesh.origin(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
            now += (p[3 * a] * (p[3 * b + 1] * p[3 * c + 2] - p[3 * b + 2] * p[3 * c + 1])
                    - p[3 * a + 1] * (p[3 * b] * p[3 * c + 2] - p[3 * b + 2] * p[3 * c])
                    + p[3 * a + 2] * (p[3 * b] * p[3 * c + 1] - p[3 * b + 1] * p[3 * c])) / 6;
            double area = Vec3.length(cross) / 2;
            for (int v : new int[] {a, b, c}) {
                for (int k = 0; k < 3; k++) {
                    normal[3 * v + k] += cross[k];
                }
                weightedArea += weight[v] * area / 3;
            }
        }
        if (!(weightedArea > 0)) {
            return;
        }
        double offset = (volume - now) / weightedArea;
        for (int v = 0; v < slots; v++) {
            if (mesh.isVertexDeleted(v) || rim[v]) {
                continue;
            }
            double len = Vec3.length(normal, 3 * v);
            if (len > 0) {
                for (int k = 0; k < 3; k++) {
                    p[3 * v + k] += weight[v] * offset * normal[3 * v + k] / len;
                }
            }
        }
        mesh.setPositions(p);
    }
}
