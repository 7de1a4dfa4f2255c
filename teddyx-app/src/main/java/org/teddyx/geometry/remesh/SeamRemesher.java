package org.teddyx.geometry.remesh;

import java.util.ArrayDeque;
import java.util.Arrays;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;

/**
 * The isotropic remeshing ({@link IsotropicRemesher}) confined to the faces within a few edge
 * rings of a seam, such as a cut face's rim or the joint of an extruded part, and projected onto a
 * smooth blend of the two sides instead of the crease between them: each round splits, collapses,
 * flips, relaxes and projects, then places the region's vertices on the thin-plate surface over
 * the rest ({@link ThinPlateFairing}), which the next round projects onto. The crease becomes a
 * rounded fillet a few edges wide, of even triangles; every vertex further from the seam, and
 * every face of such vertices only, is kept exactly. See docs/cutting.md and docs/extrusion.md.
 */
public final class SeamRemesher {
    /** Remeshing rounds, each followed by the thin-plate blend. */
    static final int ROUNDS = 4;
    /** Rounds after the last blend, which even the triangles on it. */
    static final int SETTLING_ROUNDS = 2;

    /**
     * The remeshed figure.
     *
     * @param mesh the closed figure
     * @param source for each of its vertices, the input vertex it is or was split from
     * @param kept for each of its vertices, whether it is an input vertex left exactly where it was
     */
    public record Remeshed(TriangleMesh mesh, int[] source, boolean[] kept) {}

    private SeamRemesher() {}

    /**
     * {@code figure}, a closed manifold, remeshed over the vertices fewer than {@code rings} edge
     * rings from the {@code seam} vertices, at {@link #SHORTER} of the mean length of their edges;
     * closed, manifold and of the same genus.
     */
    public static Remeshed remesh(TriangleMesh figure, boolean[] seam, int rings) {
        return remesh(figure, seam, rings, new boolean[figure.vertexCount()]);
    }

    /**
     * The same, the {@code alsoFree} vertices remeshed too however far from the seam they lie
     * (an extruded part, all of it new), each kept the closer to the surface as it was the
     * further it lies from the seam.
     */
    public static Remeshed remesh(TriangleMesh figure, boolean[] seam, int rings, boolean[] alsoFree) {
        int n = figure.vertexCount();
        int[] ring = distances(figure, seam, rings + 1);
        boolean[] held = new boolean[n];
        for (int v = 0; v < n; v++) {
            held[v] = !alsoFree[v] && (ring[v] < 0 || ring[v] >= rings);
            if (!held[v]) {
                ring[v] = Math.min(ring[v] < 0 ? rings : ring[v], rings);
            }
        }
        double length = SHORTER * meanFreeEdge(figure, held);
        IsotropicRemesher r = IsotropicRemesher.confined(figure, length, held);
        TriangleMesh raw = near(figure, ring, rings);
        r.projectOnto(raw);
        NearestSurface crease = new NearestSurface(raw, length);
        SeamDistance toSeam = new SeamDistance(figure, seam);
        HalfEdgeMesh mesh = r.mesh();
        for (int round = 0; round < ROUNDS + SETTLING_ROUNDS; round++) {
            r.round();
            if (round < ROUNDS) {
                int slots = mesh.vertexSlots();
                boolean[] free = new boolean[slots];
                double[] anchor = mesh.copyPositions();
                double[] weight = new double[slots];
                for (int v = 0; v < slots; v++) {
                    free[v] = !mesh.isVertexDeleted(v) && !r.isHeld(v);
                    if (free[v]) {
                        crease.project(anchor, 3 * v);
                        weight[v] = anchorWeight(toSeam.distance(mesh.x(v), mesh.y(v), mesh.z(v)) / (rings * length));
                    }
                }
                ThinPlateFairing.fair(mesh, free, anchor, weight);
                r.projectOnto(region(mesh, r));
            }
        }
        int[] source = new int[mesh.vertexCount()];
        boolean[] kept = new boolean[source.length];
        for (int v = 0, k = 0; v < mesh.vertexSlots(); v++) {
            if (!mesh.isVertexDeleted(v)) {
                source[k] = r.source(v);
                kept[k++] = r.isHeld(v);
            }
        }
        // The remeshing's own moves, as over a whole figure, can leave a face turned over where the
        // region crosses a fold of the figure; they are unfolded as there, the kept vertices held.
        return new Remeshed(FoldRepair.repair(mesh.toTriangleMesh(), kept), source, kept);
    }

    /**
     * How strongly a free vertex keeps to the surface as it was, at {@code share} of the
     * region's width from the seam: nothing near the seam, where the crease is to be rounded, and
     * growing as its fourth power, so that the blend stays narrow and the figure's own shape is
     * kept where the region meets the rest (a weaker or flatter pull, measured on the cut's random
     * cases, took up to a fifth of the volume of a cut tip; a stronger one left creases of 65
     * degrees).
     */
    static double anchorWeight(double share) {
        double s2 = Math.min(share, MAX_SHARE) * Math.min(share, MAX_SHARE);
        return ANCHOR * s2 * s2;
    }

    /** The pull's weight at the region's width from the seam. */
    static final double ANCHOR = 5;
    /** Beyond twice the region's width (on a part remeshed whole) the pull grows no more: it keeps the vertex on the surface already. */
    static final double MAX_SHARE = 2;

    /**
     * The region's target edge length over its edges' mean as they were: shorter edges turn a
     * rounded crease by fewer degrees each, within the figure-quality bound of the edge lengths'
     * spread (0.19 at most on the cut's random cases, against 0.35 allowed; 0.5 came to 0.35).
     */
    static final double SHORTER = 0.7;

    /** Each vertex's distance in edges from the seam, up to {@code limit}; -1 beyond it. */
    static int[] distances(TriangleMesh figure, boolean[] seam, int limit) {
        int n = figure.vertexCount();
        int[][] rings = VertexRings.of(figure.triangles(), n);
        int[] ring = new int[n];
        Arrays.fill(ring, -1);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int v = 0; v < n; v++) {
            if (seam[v]) {
                ring[v] = 0;
                queue.add(v);
            }
        }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            if (ring[v] == limit) {
                continue;
            }
            for (int w : rings[v]) {
                if (ring[w] < 0) {
                    ring[w] = ring[v] + 1;
                    queue.add(w);
                }
            }
        }
        return ring;
    }

    /** The mean length of the edges with a free end: the region's own scale. */
    private static double meanFreeEdge(TriangleMesh m, boolean[] held) {
        int[] t = m.triangles();
        double sum = 0;
        int count = 0;
        for (int i = 0; i < t.length; i++) {
            int a = t[i], b = t[i % 3 == 2 ? i - 2 : i + 1];
            if (!held[a] || !held[b]) {
                sum += Math.sqrt(sq(m.x(a) - m.x(b)) + sq(m.y(a) - m.y(b)) + sq(m.z(a) - m.z(b)));
                count++;
            }
        }
        return sum / count;
    }

    /** The faces with a corner within {@code rings} of the seam: the region and the held ring round it. */
    private static TriangleMesh near(TriangleMesh m, int[] ring, int rings) {
        int[] t = m.triangles();
        int[] out = new int[t.length];
        int k = 0;
        for (int f = 0; f < t.length; f += 3) {
            if (within(ring, t[f], rings) || within(ring, t[f + 1], rings) || within(ring, t[f + 2], rings)) {
                System.arraycopy(t, f, out, k, 3);
                k += 3;
            }
        }
        return new TriangleMesh(m.positions(), Arrays.copyOf(out, k));
    }

    private static boolean within(int[] ring, int v, int rings) {
        return ring[v] >= 0 && ring[v] <= rings;
    }

    /** The faces with a free corner, and those next to them, as the mesh is now. */
    private static TriangleMesh region(HalfEdgeMesh mesh, IsotropicRemesher r) {
        boolean[] near = new boolean[mesh.vertexSlots()];
        for (int v = 0; v < near.length; v++) {
            if (!mesh.isVertexDeleted(v) && !r.isHeld(v)) {
                near[v] = true;
                int h0 = mesh.halfEdge(v), h = h0;
                do {
                    near[mesh.target(h)] = true;
                    h = mesh.rotate(h);
                } while (h != h0);
            }
        }
        int[] out = new int[3 * mesh.faceCount()];
        int k = 0;
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            int h = mesh.faceHalfEdge(f);
            int a = mesh.target(h), b = mesh.target(mesh.next(h)), c = mesh.target(mesh.next(mesh.next(h)));
            if (near[a] || near[b] || near[c]) {
                out[k++] = a;
                out[k++] = b;
                out[k++] = c;
            }
        }
        return new TriangleMesh(mesh.copyPositions(), Arrays.copyOf(out, k));
    }

    private static double sq(double v) {
        return v * v;
    }
}
