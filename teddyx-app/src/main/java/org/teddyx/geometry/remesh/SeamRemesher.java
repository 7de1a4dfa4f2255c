package org.teddyx.geometry.remesh;

import java.util.Arrays;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;

/**
 * The isotropic remeshing ({@link IsotropicRemesher}) confined to a band round a seam, such as a
 * cut face's rim or the joint of an extruded part, and projected onto a smooth blend of the two
 * sides instead of the crease between them: each round splits, collapses, flips, relaxes and
 * projects, then places the band's vertices on the thin-plate surface over the rest
 * ({@link ThinPlateFairing}), which the next round projects onto. The band is as wide as the
 * crease needs ({@link SeamReach}: a few edges where the sides meet at a right angle, more where
 * they meet at a sharp wedge), so the crease becomes a rounded fillet of even triangles; every
 * vertex further from the seam, and every face of such vertices only, is kept exactly. See
 * docs/cutting.md and docs/extrusion.md.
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
     * {@code figure}, a closed manifold, remeshed over the band round the {@code seam} vertices,
     * {@code rings} of the figure's edges at the seam wide where the crease is a right angle or
     * less and wider where it is sharper ({@link SeamReach}), at {@link #SHORTER} of the mean
     * length of the band's edges; closed, manifold and of the same genus.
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
        double unit = seamEdge(figure, seam);
        SeamReach reach = SeamReach.of(figure, seam, rings * unit, WIDEST * unit);
        double[] share = reach.shares(figure, seam, 2);
        boolean[] held = new boolean[n];
        for (int v = 0; v < n; v++) {
            held[v] = !alsoFree[v] && !(share[v] < 1);
        }
        double length = SHORTER * meanFreeEdge(figure, held);
        SizeField graded = (x, y, z) -> length * (AT_SEAM + (1 - AT_SEAM) * Math.min(1, reach.share(x, y, z) / GRADED_SHARE));
        IsotropicRemesher r = IsotropicRemesher.confined(figure, length, held, rings >= GRADED_FROM_RINGS ? graded : null);
        TriangleMesh raw = near(figure, held);
        r.projectOnto(raw);
        NearestSurface crease = new NearestSurface(raw, length);
        HalfEdgeMesh mesh = r.mesh();
        double volume = MeshQuality.volume(figure), pull = 1;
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
                        weight[v] = pull * anchorWeight(reach.share(mesh.x(v), mesh.y(v), mesh.z(v)));
                    }
                }
                double[] before = mesh.copyPositions();
                ThinPlateFairing.fair(mesh, free, anchor, weight);
                // The blend may take at most VOLUME_BUDGET of the figure's volume: where it takes
                // more (a small tip cut off, its rim a sharp crease nearly all round), the pull back
                // to the figure is made stronger, for this round and those after, until it does not.
                for (int t = 0; t < TIGHTENINGS && MeshQuality.volume(mesh.toTriangleMesh()) < (1 - VOLUME_BUDGET) * volume; t++) {
                    pull *= TIGHTENING;
                    for (int v = 0; v < slots; v++) {
                        weight[v] *= TIGHTENING;
                    }
                    mesh.setPositions(before.clone());
                    ThinPlateFairing.fair(mesh, free, anchor, weight);
                }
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
     * How strongly a free vertex keeps to the surface as it was, at {@code share} of the band's
     * reach from the seam: nothing near the seam, where the crease is to be rounded, and growing
     * as its sixth power, so that the fillet takes most of the band and the figure's own shape is
     * kept where the band meets the rest. With the fourth power, a twelfth of this weight and a
     * band of six rings, the worst 1 % of the band's dihedral angles on the cut's random cases lay
     * 1-2 of the figure's edges from the rim (SeamEdgeBench): the pull held all but the band's
     * first few edges, so the fillet was a few edges wide however wide the band.
     */
    static double anchorWeight(double share) {
        double s = Math.min(share, MAX_SHARE), s2 = s * s;
        return ANCHOR * s2 * s2 * s2;
    }

    /** The pull's weight at the band's reach from the seam. */
    static final double ANCHOR = 60;
    /** Beyond twice the band's reach (on a part remeshed whole) the pull grows no more: it keeps the vertex on the surface already. */
    static final double MAX_SHARE = 2;

    /**
     * The share of the figure's volume the blend may take. A fillet round enough for a sharp
     * crease takes more where the crease runs nearly all round a small part (a tip cut off, its
     * rim a wedge): there the pull back to the figure is made {@link #TIGHTENING} times stronger,
     * at most {@link #TIGHTENINGS} times a round, until the blend keeps the rest, which narrows
     * the fillet on that part alone.
     */
    static final double VOLUME_BUDGET = 0.07;
    static final int TIGHTENINGS = 2;
    static final double TIGHTENING = 4;

    /**
     * The widest reach of the band, in the figure's edges at the seam: a crease of 126 degrees
     * reaches it from a right angle's eight; a sharper one (up to 150 on the random cuts) is
     * rounded within it. Twelve left the random cuts' edited region at a dihedral p99 of up to
     * 22.7 on the cases that keep more than a tip, sixteen 22.4 (and 17.7 where twelve left 22.2),
     * twenty much the same.
     */
    static final double WIDEST = 16;

    /**
     * The band's target edge length over its edges' mean as they were: shorter edges turn a
     * rounded crease by fewer degrees each, within the figure-quality bound of the edge lengths'
     * spread (0.23 at most on the cut's random cases and 0.28 on the extrusions', against 0.35
     * allowed; 0.6 came to 0.26 on the cuts, 0.5 to 0.35).
     */
    static final double SHORTER = 0.65;

    /**
     * The band's edges at the seam, as a share of its length ({@link #SHORTER}), growing in
     * proportion to the distance until {@link #GRADED_SHARE} of the band's reach, where they are
     * its length: the fillet turns through the crease's angle in more, shorter edges where it
     * bends most, and the band stays even beyond. On the extrusions' and cavities' 55 random
     * cases the edited region's dihedral p99 met 15 degrees in 41 (23 at one length) with the
     * spread at most 0.341 (0.277); 0.5 met it in 45 but three spreads passed 0.35, and reaching
     * three quarters of the band 43, with two.
     */
    static final double AT_SEAM = 0.6;
    /** The share of the band's reach from the seam at which its edges are back at its length. */
    static final double GRADED_SHARE = 0.5;
    /**
     * Bands of fewer rings are not graded: a narrower band is the cut's fallback where the full
     * one crosses or folds (a sliver's wedge), and graded in its two rings the slanted U's sliver
     * folded by 142 degrees where at one length it stays under 60.
     */
    static final int GRADED_FROM_RINGS = 6;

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

    /** The faces with a free corner and those next to them: the region and the held ring round it. */
    private static TriangleMesh near(TriangleMesh m, boolean[] held) {
        int[] t = m.triangles();
        boolean[] touched = new boolean[m.vertexCount()];
        for (int f = 0; f < t.length; f += 3) {
            if (!held[t[f]] || !held[t[f + 1]] || !held[t[f + 2]]) {
                touched[t[f]] = touched[t[f + 1]] = touched[t[f + 2]] = true;
            }
        }
        int[] out = new int[t.length];
        int k = 0;
        for (int f = 0; f < t.length; f += 3) {
            if (touched[t[f]] || touched[t[f + 1]] || touched[t[f + 2]]) {
                System.arraycopy(t, f, out, k, 3);
                k += 3;
            }
        }
        return new TriangleMesh(m.positions(), Arrays.copyOf(out, k));
    }

    /** The mean length of the figure's edges at the seam: the unit the band's reach is measured in. */
    private static double seamEdge(TriangleMesh m, boolean[] seam) {
        boolean[] held = new boolean[seam.length];
        for (int v = 0; v < held.length; v++) {
            held[v] = !seam[v];
        }
        return meanFreeEdge(m, held);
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
