package org.teddyx.geometry.cutting;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.remesh.SeamRemesher;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.SelfIntersections;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;

/**
 * Teddy's cutting (Igarashi et al. 1999, Section 4.3): a stroke drawn across a closed figure, the
 * figure seen along its z axis, cuts off the part on one side of it; the cut face closes the part
 * kept. The stroke stands as a vertical fence ({@link CuttingFence}); each triangle is kept, dropped
 * or clipped where the fence crosses its edges; the rim so opened is one or more loops on the
 * fence, each closed by an even triangulation ({@link CutFace}).
 *
 * <p>Where the fence passes close to a vertex (within a fifth of an edge from it), the vertex is
 * moved along that edge onto the fence instead of clipping the edge there, so the rim has no
 * sliver triangles; the surface is unchanged elsewhere.
 */
public final class Cutting {
    /** How near a vertex, as a share of the edge, the fence moves it instead of clipping. */
    static final double SNAP = 0.2;

    private final TriangleMesh figure;
    private final CuttingFence fence;
    private final int keep;
    private double[] p;
    private int[] side;
    /** The fence's length to each vertex on it (NaN for the others). */
    private double[] along;
    /** Each vertex's colour when the figure is painted (a crossing takes its edge's blend), else null. */
    private int[] color;
    private int vertices;

    private final boolean rounded;

    private Cutting(TriangleMesh figure, CuttingFence fence, CutSide keep, boolean rounded) {
        this.figure = figure;
        this.fence = fence;
        this.keep = keep == CutSide.RIGHT ? 1 : -1;
        this.rounded = rounded;
    }

    /**
     * Cuts a closed, manifold figure with a stroke in its x-y plane, keeping {@code keep}'s side,
     * the crease at the cut face's rim remeshed onto a rounded blend ({@link SeamRemesher}).
     *
     * @throws InvalidCutException when the stroke is unusable or leaves the figure whole or empty,
     * or when the figure is not a closed manifold or the cut face would not be a simple polygon
     */
    public static Cut cut(TriangleMesh figure, double[] strokeX, double[] strokeY, CutSide keep) {
        return cut(figure, strokeX, strokeY, keep, true);
    }

    /**
     * The same, the rim rounded or left sharp (Teddy's own cut: the flat face meets the figure at
     * an edge; the figure elsewhere and the face are exactly where the cut put them).
     *
     * @throws InvalidCutException when the stroke is unusable or leaves the figure whole or empty,
     * or when the figure is not a closed manifold or the cut face would not be a simple polygon
     */
    public static Cut cut(TriangleMesh figure, double[] strokeX, double[] strokeY, CutSide keep, boolean rounded) {
        double[] b = figure.bounds();
        CuttingFence fence = CuttingFence.of(strokeX, strokeY, new double[] {b[0], b[1], b[3], b[4]});
        try {
            HalfEdgeMesh.of(figure);
        } catch (NonManifoldMeshException e) {
            throw new InvalidCutException("the figure is not a closed manifold mesh: " + e.getMessage());
        }
        return new Cutting(figure, fence, keep, rounded).run();
    }

    private Cut run() {
        classify();
        snapNearVertices();
        int[] kept = clip();
        compact(kept);
        List<int[]> loops = RimLoops.of(kept, vertices);
        CutFace face = CutFace.close(loops, p, along, vertices, fence);
        int[] all = Arrays.copyOf(kept, kept.length + face.triangles().length);
        System.arraycopy(face.triangles(), 0, all, kept.length, face.triangles().length);
        double[] positions = Arrays.copyOf(p, 3 * vertices + face.positions().length);
        System.arraycopy(face.positions(), 0, positions, 3 * vertices, face.positions().length);
        boolean[] rim = new boolean[positions.length / 3];
        for (int[] loop : loops) {
            for (int v : loop) {
                rim[v] = true;
            }
        }
        TriangleMesh result = color == null ? new TriangleMesh(positions, all)
                : new TriangleMesh(positions, all, faceColors(loops, face.starts(), positions.length / 3));
        try {
            HalfEdgeMesh.of(result);
        } catch (NonManifoldMeshException e) {
            throw new InvalidCutException("the cut face does not close the figure: " + e.getMessage());
        }
        Cut sharp = new Cut(result, loops.size(), face.triangles().length / 3, 0);
        if (!rounded) {
            return sharp;
        }
        return roundedCut(result, loops, rim, sharp);
    }

    /**
     * A figure remeshed round some of the cut's rims: the mesh, each vertex's vertex of the sharp
     * cut, whether it is that vertex where it was, and which rims were rounded.
     */
    private record Blend(TriangleMesh mesh, int[] source, boolean[] exact, boolean[] rounded) {
        /** {@code next}, made from this blend's mesh, with its vertices traced back to the sharp cut. */
        Blend then(SeamRemesher.Remeshed next, boolean[] rounded) {
            int[] composed = new int[next.mesh().vertexCount()];
            boolean[] stillExact = new boolean[composed.length];
            for (int v = 0; v < composed.length; v++) {
                int before = next.source()[v];
                composed[v] = source[before];
                stillExact[v] = next.kept()[v] && exact[before];
            }
            return new Blend(next.mesh(), composed, stillExact, rounded);
        }
    }

    /**
     * The sharp cut {@code result} with its rims rounded. The blend is checked exactly: where it
     * would cross the figure the sharp rim is kept, for a figure that crosses itself cannot be
     * printed, felt or cut again; only the rims whose bands the crossing faces lie in (a sliver
     * of the part kept, cut off at a corner of it, cannot be rounded, and took the rounding of
     * every other face with it), and those are tried again over a narrower band.
     */
    private Cut roundedCut(TriangleMesh result, List<int[]> loops, boolean[] rim, Cut sharp) {
        Blend blend = fullBands(result, loops, rim);
        if (count(blend.rounded()) < loops.size()) {
            blend = narrowerOnSharpRims(blend, loops, rim);
        }
        if (count(blend.rounded()) == loops.size()) {
            blend = narrowerWhereFolded(blend, result, loops, rim);
        }
        if (count(blend.rounded()) == 0) {
            return sharp;
        }
        return new Cut(blend.mesh(), loops.size(), faceTriangles(blend.mesh(), blend.source(), rim, vertices), count(blend.rounded()));
    }

    /**
     * Every rim at the full band, then without the rims a crossing lay at; the sharp cut itself,
     * no rim rounded, when none is left. A sharp cut that crosses itself already keeps the first
     * blend (every rim rounded), crossing or not.
     */
    private static Blend fullBands(TriangleMesh result, List<int[]> loops, boolean[] rim) {
        int[] loopOf = nearestLoop(result, loops);
        boolean[] round = new boolean[loops.size()];
        Arrays.fill(round, true);
        Boolean sharpCrosses = null;
        while (count(round) > 0) {
            SeamRemesher.Remeshed blended = SeamRemesher.remesh(result, seamOf(loops, round, rim.length), RIM_RINGS);
            List<int[]> crossings = SelfIntersections.pairs(blended.mesh(), CROSSINGS_LOOKED_AT);
            if (!crossings.isEmpty()) {
                sharpCrosses = sharpCrosses != null ? sharpCrosses : SelfIntersections.any(result);
            }
            if (crossings.isEmpty() || sharpCrosses) {
                return new Blend(blended.mesh(), blended.source(), blended.kept(), round.clone());
            }
            boolean changed = false;
            for (int[] pair : crossings) {
                for (int t : pair) {
                    for (int k = 0; k < 3; k++) {
                        int l = loopOf[blended.source()[blended.mesh().corner(t, k)]];
                        if (l >= 0 && round[l]) {
                            round[l] = false;
                            changed = true;
                        }
                    }
                }
            }
            if (!changed) {
                break;
            }
        }
        return unrounded(result, loops.size());
    }

    /** The sharp cut {@code result} as a blend of itself, none of its {@code loops} rims rounded. */
    private static Blend unrounded(TriangleMesh result, int loops) {
        int n = result.vertexCount();
        int[] self = new int[n];
        Arrays.setAll(self, v -> v);
        boolean[] exact = new boolean[n];
        Arrays.fill(exact, true);
        return new Blend(result, self, exact, new boolean[loops]);
    }

    /**
     * The rims {@code blend} left sharp, on its mesh, with a narrower band: a wedge too thin for
     * the full one (a grazing cut along the figure's side) often rounds within a few edges. Of
     * the bands that cross nothing, the one whose figure folds least is kept, if it folds less
     * than the sharp rim. The rims' vertices must have come through the blend where they were.
     */
    private static Blend narrowerOnSharpRims(Blend blend, List<int[]> loops, boolean[] rim) {
        boolean[] left = new boolean[loops.size()];
        for (int l = 0; l < loops.size(); l++) {
            left[l] = !blend.rounded()[l];
        }
        boolean[] seam = seamOf(loops, left, rim.length);
        boolean[] seamNow = new boolean[blend.mesh().vertexCount()];
        int found = 0;
        for (int v = 0; v < seamNow.length; v++) {
            if (blend.exact()[v] && seam[blend.source()[v]]) {
                seamNow[v] = true;
                found++;
            }
        }
        if (found != count(seam)) {
            return blend;
        }
        SeamRemesher.Remeshed best = leastFolding(blend.mesh(), seamNow, 0);
        if (best == null) {
            return blend;
        }
        boolean[] all = new boolean[loops.size()];
        Arrays.fill(all, true);
        return blend.then(best, all);
    }

    /**
     * {@code blend}, every rim rounded, or where it folds past the figure-quality bound and past
     * the figure's own largest angle (a wedge too thin for the full band crossing nothing: a strip
     * of the figure kept along the cut, a tip cut at a slant): first the rim nearest the fold
     * alone over a narrower band, the others keeping the full one; then, if it still folds so,
     * the sharp cut {@code result} with every rim over the narrower band that folds least, its
     * triangles' smallest-angle p5 within the bound (a narrower band turns the crease over fewer,
     * smaller triangles); and if that still folds further than the sharp rim, that rim left sharp.
     */
    private Blend narrowerWhereFolded(Blend blend, TriangleMesh result, List<int[]> loops, boolean[] rim) {
        double fold = MeshQuality.of(blend.mesh()).dihedralMax();
        double own = MeshQuality.of(figure).dihedralMax();
        if (!(fold > FOLD_BOUND && fold > own)) {
            return blend;
        }
        // First the folding rim alone over a narrower band, the others keeping the full one: a
        // sliver's wedge beside a rim that rounds well (a U's arm cut off at its slanted corner).
        Blend sharpOne = loops.size() > 1 ? foldingRimSharp(blend, result, loops, rim) : null;
        Blend alone = sharpOne == null ? null : narrowerOnSharpRims(sharpOne, loops, rim);
        if (alone != null && count(alone.rounded()) == loops.size()) {
            MeshQuality q = MeshQuality.of(alone.mesh());
            if (q.dihedralMax() < fold && q.minAngleP5() >= MIN_ANGLE_P5_BOUND) {
                blend = alone;
                fold = q.dihedralMax();
                if (!(fold > FOLD_BOUND && fold > own)) {
                    return blend;
                }
            }
        }
        SeamRemesher.Remeshed best = leastFolding(result, seamOf(loops, blend.rounded(), rim.length), MIN_ANGLE_P5_BOUND, fold);
        if (best != null) {
            blend = new Blend(best.mesh(), best.source(), best.kept(), blend.rounded());
            fold = MeshQuality.of(blend.mesh()).dihedralMax();
        }
        // A rounding that folds more than the sharp rim (a sliver's wedge folded flat, its faces
        // turned over) is worse than none: that rim is left sharp, the others kept rounded.
        if (fold > MeshQuality.of(result).dihedralMax()) {
            return sharpOne != null ? sharpOne : unrounded(result, loops.size());
        }
        return blend;
    }

    /**
     * The sharp cut {@code result} with every rim but the one nearest {@code blend}'s sharpest
     * fold over the full band, crossing nothing, that one left sharp; null when the others' full
     * band crosses.
     */
    private static Blend foldingRimSharp(Blend blend, TriangleMesh result, List<int[]> loops, boolean[] rim) {
        int v = sharpestFoldVertex(blend.mesh());
        int l = v < 0 ? -1 : nearestLoop(result, loops)[blend.source()[v]];
        if (l < 0) {
            return null;
        }
        boolean[] round = blend.rounded().clone();
        round[l] = false;
        SeamRemesher.Remeshed others = SeamRemesher.remesh(result, seamOf(loops, round, rim.length), RIM_RINGS);
        if (SelfIntersections.any(others.mesh())) {
            return null;
        }
        return unrounded(result, loops.size()).then(others, round);
    }

    /** A vertex of the edge across which {@code mesh}'s faces fold the most; -1 for no such edge. */
    private static int sharpestFoldVertex(TriangleMesh mesh) {
        Map<Long, Integer> open = new HashMap<>();
        double[] a = new double[3], b = new double[3];
        double least = 2;
        int at = -1;
        long n = mesh.vertexCount();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                int u = mesh.corner(t, k), w = mesh.corner(t, (k + 1) % 3);
                long key = Math.min(u, w) * n + Math.max(u, w);
                Integer other = open.remove(key);
                if (other == null) {
                    open.put(key, t);
                    continue;
                }
                mesh.faceNormal(t, a);
                mesh.faceNormal(other, b);
                double cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
                if (cos < least) {
                    least = cos;
                    at = u;
                }
            }
        }
        return at;
    }

    /** {@link #leastFolding(TriangleMesh, boolean[], double, double)} below the largest angle {@code mesh} has now. */
    private static SeamRemesher.Remeshed leastFolding(TriangleMesh mesh, boolean[] seam, double minAngleP5) {
        return leastFolding(mesh, seam, minAngleP5, MeshQuality.of(mesh).dihedralMax());
    }

    /**
     * Of {@code mesh} remeshed round {@code seam} over each of the {@link #NARROWER_RINGS}, the
     * one whose largest dihedral angle is least and under {@code fold}, whose smallest-angle p5 is
     * at least {@code minAngleP5}, crossing nothing; null when none is.
     */
    private static SeamRemesher.Remeshed leastFolding(TriangleMesh mesh, boolean[] seam, double minAngleP5, double fold) {
        SeamRemesher.Remeshed best = null;
        for (int rings : NARROWER_RINGS) {
            SeamRemesher.Remeshed narrow = SeamRemesher.remesh(mesh, seam, rings);
            MeshQuality q = MeshQuality.of(narrow.mesh());
            if (q.dihedralMax() < fold && q.minAngleP5() >= minAngleP5 && !SelfIntersections.any(narrow.mesh())) {
                best = narrow;
                fold = q.dihedralMax();
            }
        }
        return best;
    }
    /** The figure-quality bounds on the largest dihedral angle and the smallest angle's 5th percentile, degrees (docs/inflation.md). */
    private static final double FOLD_BOUND = 60, MIN_ANGLE_P5_BOUND = 25;

    /** The bands, in the figure's edges at the rim, tried on the rims whose full band would cross the figure. */
    private static final int[] NARROWER_RINGS = {4, 2};

    /** The vertices of the loops {@code chosen}, on a mesh of {@code vertices}. */
    private static boolean[] seamOf(List<int[]> loops, boolean[] chosen, int vertices) {
        boolean[] seam = new boolean[vertices];
        for (int l = 0; l < loops.size(); l++) {
            if (chosen[l]) {
                for (int v : loops.get(l)) {
                    seam[v] = true;
                }
            }
        }
        return seam;
    }

    private static int count(boolean[] flags) {
        int n = 0;
        for (boolean b : flags) {
            n += b ? 1 : 0;
        }
        return n;
    }

    /** How many crossing pairs of faces a try at the rounded rims looks at to find the rims to leave sharp. */
    private static final int CROSSINGS_LOOKED_AT = 64;

    /**
     * For each vertex of {@code mesh}, the rim loop nearest to it along the mesh's edges (a
     * multi-source breadth-first search from every loop's vertices), or -1 where none is reached.
     */
    private static int[] nearestLoop(TriangleMesh mesh, List<int[]> loops) {
        int n = mesh.vertexCount();
        int[] loop = new int[n];
        Arrays.fill(loop, -1);
        int[][] neighbours = VertexRings.of(mesh.triangles(), n);
        int[] queue = new int[n];
        int head = 0, tail = 0;
        for (int l = 0; l < loops.size(); l++) {
            for (int v : loops.get(l)) {
                if (loop[v] < 0) {
                    loop[v] = l;
                    queue[tail++] = v;
                }
            }
        }
        while (head < tail) {
            int v = queue[head++];
            for (int w : neighbours[v]) {
                if (loop[w] < 0) {
                    loop[w] = loop[v];
                    queue[tail++] = w;
                }
            }
        }
        return loop;
    }

    /**
     * How far, in the figure's edges, the rounded blend reaches on each side of the rim where the
     * face meets the figure at a right angle; a sharper crease (a stroke crossing the figure's
     * outline at a slant leaves up to 150 degrees between the face and the figure) reaches
     * further ({@code SeamRemesher}). Six reached a dihedral p99 over the edited region of 14.5-34
     * degrees on the random cuts, eight 12.5-30.4.
     */
    static final int RIM_RINGS = 8;

    /** The triangles of the remeshed cut faces: those whose corners all come from a face or its rim ({@code source}: each vertex's input vertex). */
    private static int faceTriangles(TriangleMesh m, int[] source, boolean[] rim, int figureVertices) {
        int count = 0;
        for (int t = 0; t < m.triangleCount(); t++) {
            boolean onFace = true;
            for (int k = 0; k < 3 && onFace; k++) {
                int s = source[m.corner(t, k)];
                onFace = s >= figureVertices || rim[s];
            }
            count += onFace ? 1 : 0;
        }
        return count;
    }

    /** Each vertex's side, with the kept side positive. */
    private void classify() {
        int n = figure.vertexCount();
        p = Arrays.copyOf(figure.positions(), 3 * n);
        side = new int[n];
        along = new double[n];
        Arrays.fill(along, Double.NaN);
        color = figure.hasColors() ? figure.colors().clone() : null;
        int kept = 0, dropped = 0;
        for (int v = 0; v < n; v++) {
            side[v] = keep * fence.side(p[3 * v], p[3 * v + 1]);
            if (side[v] == 0) {
                along[v] = fence.alongOf(p[3 * v], p[3 * v + 1]);
            }
            kept += side[v] > 0 ? 1 : 0;
            dropped += side[v] < 0 ? 1 : 0;
        }
        String keptWord = keep > 0 ? "right" : "left", droppedWord = keep > 0 ? "left" : "right";
        if (kept == 0) {
            throw new InvalidCutException("the cutting stroke leaves nothing of the figure on its " + keptWord
                    + " (the side kept); draw it across the figure, or keep the " + droppedWord);
        }
        if (dropped == 0) {
            throw new InvalidCutException("the cutting stroke does not cut the figure: all of it lies on the stroke's "
                    + keptWord + "; draw the stroke across the figure");
        }
        vertices = n;
    }

    /** Moves each vertex that an edge's crossing lies close to onto the fence there. */
    private void snapNearVertices() {
        int[] t = figure.triangles();
        double[] bestShare = new double[vertices];
        Arrays.fill(bestShare, SNAP);
        double[] snapX = new double[vertices], snapY = new double[vertices], snapZ = new double[vertices];
        double[] snapAlong = new double[vertices];
        boolean[] snap = new boolean[vertices];
        for (int c = 0; c < t.length; c++) {
            int u = t[c], v = t[c - c % 3 + (c % 3 + 1) % 3];
            if (u > v || side[u] * side[v] >= 0) {
                continue; // each crossed edge once, from its lower vertex
            }
            double[] cross = crossing(u, v);
            if (cross == null) {
                continue;
            }
            double share = cross[0];
            int near = share <= 0.5 ? u : v;
            double distance = Math.min(share, 1 - share);
            if (distance < bestShare[near]) {
                bestShare[near] = distance;
                snap[near] = true;
                snapX[near] = p[3 * u] + share * (p[3 * v] - p[3 * u]);
                snapY[near] = p[3 * u + 1] + share * (p[3 * v + 1] - p[3 * u + 1]);
                snapZ[near] = p[3 * u + 2] + share * (p[3 * v + 2] - p[3 * u + 2]);
                snapAlong[near] = cross[1];
            }
        }
        for (int v = 0; v < vertices; v++) {
            if (snap[v]) {
                p[3 * v] = snapX[v];
                p[3 * v + 1] = snapY[v];
                p[3 * v + 2] = snapZ[v];
                along[v] = snapAlong[v];
                side[v] = 0;
            }
        }
    }

    /** The crossing of edge u-v with the fence: share along u-v and the fence's length there. */
    private double[] crossing(int u, int v) {
        return fence.crossing(p[3 * u], p[3 * u + 1], p[3 * v], p[3 * v + 1]);
    }

    /**
     * The kept side's triangles, clipped: a triangle with corners on both sides keeps the polygon
     * of its kept corners and its edges' crossings (a triangle or a quadrilateral, split along its
     * shorter diagonal). Crossing points are shared by the two triangles of their edge.
     */
    private int[] clip() {
        int[] t = figure.triangles();
        Map<Long, Integer> crossings = new HashMap<>();
        List<double[]> added = new ArrayList<>();
        List<Double> addedAlong = new ArrayList<>();
        List<Integer> addedColor = new ArrayList<>();
        int[] out = new int[2 * t.length];
        int m = 0;
        int[] polygon = new int[4];
        for (int f = 0; f < t.length; f += 3) {
            boolean anyKept = false, anyDropped = false;
            for (int k = 0; k < 3; k++) {
                anyKept |= side[t[f + k]] > 0;
                anyDropped |= side[t[f + k]] < 0;
            }
            if (!anyKept) {
                continue; // dropped, or lying on the fence (its rim is closed by the cut face)
            }
            if (!anyDropped) {
                out[m++] = t[f];
                out[m++] = t[f + 1];
                out[m++] = t[f + 2];
                continue;
            }
            int corners = 0;
            for (int k = 0; k < 3; k++) {
                int a = t[f + k], b = t[f + (k + 1) % 3];
                if (side[a] >= 0) {
                    polygon[corners++] = a;
                }
                if (side[a] * side[b] < 0) {
                    long key = a < b ? ((long) a << 32) | b : ((long) b << 32) | a;
                    Integer at = crossings.get(key);
                    if (at == null) {
                        int lo = Math.min(a, b), hi = Math.max(a, b);
                        double[] cross = crossing(lo, hi);
                        // The sides differ, so the fence runs between them; rounding alone can
                        // miss it at a segment's end, where the middle of the edge is as good.
                        double share = cross != null ? cross[0] : 0.5;
                        double u = cross != null ? cross[1] : fence.alongOf(0.5 * (p[3 * lo] + p[3 * hi]), 0.5 * (p[3 * lo + 1] + p[3 * hi + 1]));
                        added.add(new double[] {p[3 * lo] + share * (p[3 * hi] - p[3 * lo]), p[3 * lo + 1] + share * (p[3 * hi + 1] - p[3 * lo + 1]),
                            p[3 * lo + 2] + share * (p[3 * hi + 2] - p[3 * lo + 2])});
                        addedAlong.add(u);
                        addedColor.add(color == null ? 0 : blend(color[lo], color[hi], share));
                        at = vertices + added.size() - 1;
                        crossings.put(key, at);
                    }
                    polygon[corners++] = at;
                }
            }
            m = emitPolygon(polygon, corners, out, m, added);
        }
        int n = vertices + added.size();
        p = Arrays.copyOf(p, 3 * n);
        along = Arrays.copyOf(along, n);
        if (color != null) {
            color = Arrays.copyOf(color, n);
        }
        for (int i = 0; i < added.size(); i++) {
            System.arraycopy(added.get(i), 0, p, 3 * (vertices + i), 3);
            along[vertices + i] = addedAlong.get(i);
            if (color != null) {
                color[vertices + i] = addedColor.get(i);
            }
        }
        vertices = n;
        return Arrays.copyOf(out, m);
    }

    private int emitPolygon(int[] polygon, int corners, int[] out, int m, List<double[]> added) {
        if (corners == 3) {
            out[m++] = polygon[0];
            out[m++] = polygon[1];
            out[m++] = polygon[2];
        } else if (corners == 4) {
            int start = distance(polygon[0], polygon[2], added) <= distance(polygon[1], polygon[3], added) ? 0 : 1;
            int a = polygon[start], b = polygon[start + 1], c = polygon[start + 2], d = polygon[(start + 3) % 4];
            out[m++] = a;
            out[m++] = b;
            out[m++] = c;
            out[m++] = a;
            out[m++] = c;
            out[m++] = d;
        } else {
            throw new IllegalStateException("a clipped triangle has " + corners + " corners");
        }
        return m;
    }

    private double distance(int a, int b, List<double[]> added) {
        double[] pa = position(a, added), pb = position(b, added);
        return Math.hypot(Math.hypot(pa[0] - pb[0], pa[1] - pb[1]), pa[2] - pb[2]);
    }

    private double[] position(int v, List<double[]> added) {
        return v < vertices ? new double[] {p[3 * v], p[3 * v + 1], p[3 * v + 2]} : added.get(v - vertices);
    }

    /** Drops the vertices no kept triangle uses, renumbering the triangles in place. */
    private void compact(int[] triangles) {
        int[] renumber = new int[vertices];
        Arrays.fill(renumber, -1);
        int n = 0;
        int[] old = new int[vertices];
        for (int i = 0; i < triangles.length; i++) {
            int v = triangles[i];
            if (renumber[v] < 0) {
                renumber[v] = n;
                old[n++] = v;
            }
            triangles[i] = renumber[v];
        }
        double[] np = new double[3 * n], na = new double[n];
        int[] nc = color == null ? null : new int[n];
        for (int i = 0; i < n; i++) {
            System.arraycopy(p, 3 * old[i], np, 3 * i, 3);
            na[i] = along[old[i]];
            if (nc != null) {
                nc[i] = color[old[i]];
            }
        }
        p = np;
        along = na;
        color = nc;
        vertices = n;
    }

    /** The painted figure's colours with each cut face's new vertices in the mean colour of its rim. */
    private int[] faceColors(List<int[]> loops, int[] faceStarts, int total) {
        int[] out = Arrays.copyOf(color, total);
        for (int f = 0; f < loops.size(); f++) {
            long r = 0, g = 0, b = 0;
            for (int v : loops.get(f)) {
                r += color[v] >> 16 & 0xff;
                g += color[v] >> 8 & 0xff;
                b += color[v] & 0xff;
            }
            int m = loops.get(f).length;
            int mean = (int) (r / m) << 16 | (int) (g / m) << 8 | (int) (b / m);
            int end = f + 1 < loops.size() ? faceStarts[f + 1] : total;
            for (int v = faceStarts[f]; v < end; v++) {
                out[v] = mean;
            }
        }
        return out;
    }

    /** The colour a share of the way from a to b, channel by channel. */
    static int blend(int a, int b, double share) {
        int out = 0;
        for (int shift = 16; shift >= 0; shift -= 8) {
            int ca = a >> shift & 0xff, cb = b >> shift & 0xff;
            out |= (int) Math.round(ca + share * (cb - ca)) << shift;
        }
        return out;
    }
}
