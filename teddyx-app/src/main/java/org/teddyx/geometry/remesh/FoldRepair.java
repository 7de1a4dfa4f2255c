package org.teddyx.geometry.remesh;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.Vec3;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;

/**
 * Unfolds the faces a remeshed figure was left with turned over. Where the inflated surface the
 * remesher follows is itself folded (a deep concave notch in the stroke, a long thin tip), the
 * projection onto it carries the fold into the new mesh: a few faces face against their
 * neighbours and show as dark specks and 180-degree creases. Each round first flips the edges
 * across which a turned face folds back onto its neighbour, where the other diagonal of the two
 * faces lies flat, and else moves the corners of the turned faces, and their neighbours,
 * half-way to the mean of their neighbours, and only those; the rest of the figure does not move,
 * and a rim vertex (at z = 0, where the inflation puts the stroke) stays in the drawing plane. One to a few dozen rounds unfold a fold; the result is
 * kept only when every fold is gone, for on a figure too thin or too spiky to unfold (a sliver of
 * a stroke, a star of ten thousand spikes) the rounds would only wear its tips into slivers.
 */
final class FoldRepair {
    /** At most this many rounds: a fold that is not gone by then is in a figure too thin to unfold. */
    static final int MAX_ROUNDS = 60;
    private static final double STEP = 0.5;

    private FoldRepair() {}

    /** {@code figure} with its turned-over faces unfolded, or {@code figure} itself when it has none or they do not all unfold. */
    static TriangleMesh repair(TriangleMesh figure) {
        return repair(figure, new boolean[figure.vertexCount()]);
    }

    /**
     * The same with the {@code held} vertices, and every face of held vertices only, left as
     * they are (a confined remeshing's, {@link SeamRemesher}).
     */
    static TriangleMesh repair(TriangleMesh figure, boolean[] held) {
        boolean[] turned = MeshQuality.invertedFaces(figure);
        if (count(turned) == 0) {
            return figure;
        }
        int n = figure.vertexCount();
        int[] f = figure.triangles();
        int[][] rings = VertexRings.of(f, n);
        double[] p = figure.positions().clone();
        double[] next = new double[p.length];
        double[] weight = new double[n];
        TriangleMesh now = figure;
        boolean mayFlip = true;
        for (int round = 0; round < MAX_ROUNDS && count(turned) > 0; round++) {
            TriangleMesh flipped = mayFlip ? flipFolds(now, turned, held) : null;
            boolean[] afterFlips = flipped == null ? null : MeshQuality.invertedFaces(flipped);
            if (afterFlips != null && count(afterFlips) <= count(turned)) {
                // A flip round that does not help is followed by a smoothing one, so that flips
                // which turn a neighbour over cannot swing back and forth.
                mayFlip = count(afterFlips) < count(turned);
                now = flipped;
                f = now.triangles();
                rings = VertexRings.of(f, n);
                turned = afterFlips;
                continue;
            }
            mayFlip = true;
            java.util.Arrays.fill(weight, 0);
            for (int t = 0; t < turned.length; t++) {
                if (turned[t]) {
                    for (int c = 0; c < 3; c++) {
                        int v = f[3 * t + c];
                        weight[v] = held[v] ? 0 : 1;
                        for (int w : rings[v]) {
                            weight[w] = held[w] ? 0 : 1;
                        }
                    }
                }
            }
            VertexRings.umbrellaStep(p, next, rings, weight, STEP);
            for (int v = 0; v < n; v++) {
                if (p[3 * v + 2] == 0) {
                    next[3 * v + 2] = 0; // the rim stays in the drawing plane
                }
            }
            double[] swap = p;
            p = next;
            next = swap;
            now = now.withPositions(p.clone());
            turned = MeshQuality.invertedFaces(now);
        }
        return count(turned) == 0 ? now : figure;
    }

    /**
     * {@code figure} with every edge flipped across which a turned face folds onto its neighbour
     * (their normals more than 90 degrees apart) and whose other diagonal leaves the two new faces
     * within 90 degrees of each other, neither of its ends held; {@code null} when there is no such edge.
     */
    private static TriangleMesh flipFolds(TriangleMesh figure, boolean[] turned, boolean[] held) {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(figure); // face t is triangle t
        double[] a = new double[3], b = new double[3];
        boolean any = false;
        for (int t = 0; t < turned.length; t++) {
            if (!turned[t]) {
                continue;
            }
            int h0 = mesh.faceHalfEdge(t), h = h0;
            do {
                int next = mesh.next(h);
                mesh.faceCross(mesh.face(h), a);
                mesh.faceCross(mesh.face(HalfEdgeMesh.twin(h)), b);
                boolean free = !held[mesh.origin(h)] && !held[mesh.target(h)]; // both new faces keep a free corner
                if (free && Vec3.dot(a, b) < 0 && mesh.isFlipOk(h)) {
                    mesh.flip(h);
                    mesh.faceCross(mesh.face(h), a);
                    mesh.faceCross(mesh.face(HalfEdgeMesh.twin(h)), b);
                    if (Vec3.dot(a, b) > 0 && Vec3.length(a) > 0 && Vec3.length(b) > 0) {
                        any = true;
                        break; // this face is changed: its other edges wait for the next round
                    }
                    mesh.flip(h); // the other diagonal folds as well: back to the first
                }
                h = next;
            } while (h != h0);
        }
        return any ? mesh.toTriangleMesh() : null;
    }

    private static int count(boolean[] flags) {
        int n = 0;
        for (boolean b : flags) {
            if (b) {
                n++;
            }
        }
        return n;
    }
}
