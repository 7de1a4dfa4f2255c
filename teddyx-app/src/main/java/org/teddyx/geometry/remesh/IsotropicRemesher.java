package org.teddyx.geometry.remesh;

import java.util.Arrays;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * Isotropic remeshing of an inflated figure (Botsch and Kobbelt 2004, "A remeshing approach to
 * multiresolution modeling"): for a target edge length L, split edges longer than 4/3 L, collapse
 * edges shorter than 4/5 L, flip edges to bring valences towards 6, relax every vertex towards the
 * area-weighted centroid of its triangles within its tangent plane, and project it back onto the
 * figure it started from; a few rounds, then {@link VolumeFairing}. With a triangle budget
 * ({@link RemeshOptions#withAdaptiveTriangles}) the target varies over the figure with its
 * curvature ({@link CurvatureSizing}), and the later rounds project onto the remeshed figure
 * faired, which has none of the inflation's ribs. With a {@link SizeField} from the figure's own
 * shape (the medial radius of the stroke), the target is the field's where it is shorter than the
 * uniform length, and the rounds project onto the figure as inflated, graded as finely.
 *
 * <p>The silhouette is the stroke: vertices on the rim (z = 0) stay on the rim polyline, rim
 * edges are split on it and collapsed only along it, and no other edge may join two rim vertices,
 * so the rim stays one closed loop of edges. Every operation is checked first: the half-edge
 * mesh's {@code isCollapseOk} / {@code isFlipOk} keep it a closed manifold of the same genus, and
 * the geometric checks here refuse a collapse that would make an edge longer than 4/3 L or turn
 * a triangle over, and a flip across a crease. The rounds are counted, never run to convergence.
 * See docs/inflation.md for the measurements. {@link SeamRemesher} runs the same rounds confined
 * to the vertices near a seam of an edited figure, the rest held.
 */
public final class IsotropicRemesher {
    /** Triangles the derived target length aims at for a whole figure. */
    static final int TARGET_TRIANGLES = 8000;

    private final HalfEdgeMesh mesh;
    private NearestSurface surface;
    private final Silhouette silhouette;
    /** The uniform length: the sizes' scale, the grids' cell. */
    private final double length;
    private final int maxVertices;
    private boolean[] rim;
    /** Whether a vertex may move only within its half of the figure (with the adaptive sizing and its surface fairing). */
    private final boolean keepHalves;
    /** Each vertex's target edge length; an edge's target is the mean of its two ends'. */
    private double[] size;
    /**
     * Each vertex's triangle of the projection surface at its last projection, or -1: the first
     * bound of its next search (a split's new vertex starts from its edge's first end's).
     */
    private int[] lastTriangle;
    /**
     * The vertices no operation may touch (a confined remeshing, {@link SeamRemesher}): they
     * do not move, and no edge at one of them is split, collapsed or flipped, so every face
     * whose corners are all held stays as it was. All false for a whole figure.
     */
    private boolean[] held;
    /** Whether this is a confined remeshing (held vertices; no volume fairing after, and a fold repair that unturns faces only). */
    private boolean confined;
    /** For each vertex slot, the input vertex it is or was split from (a split takes its edge's origin's). */
    private int[] source;

    /** The figure's own sizes where it asks for shorter edges than {@link #length}, or null. */
    private final SizeField field;

    private final double[] n0 = new double[3], n1 = new double[3], m0 = new double[3], m1 = new double[3];

    private IsotropicRemesher(TriangleMesh input, double length, boolean withRim, boolean adaptive, SizeField field) {
        this(input, input, length, withRim, adaptive, field);
    }

    /** The remesher of {@code input}, projecting onto {@code target}. */
    private IsotropicRemesher(TriangleMesh input, TriangleMesh target, double length, boolean withRim, boolean adaptive, SizeField field) {
        this.mesh = HalfEdgeMesh.of(input);
        this.length = length;
        this.field = field;
        this.size = new double[mesh.vertexSlots()];
        Arrays.fill(size, length);
        this.surface = new NearestSurface(target, length);
        this.lastTriangle = new int[mesh.vertexSlots()];
        Arrays.fill(lastTriangle, -1);
        this.silhouette = withRim ? Silhouette.of(input, length) : null;
        this.rim = new boolean[mesh.vertexSlots()];
        this.held = new boolean[mesh.vertexSlots()];
        this.source = new int[mesh.vertexSlots()];
        Arrays.setAll(source, v -> v);
        for (int v = 0; v < rim.length && withRim; v++) {
            rim[v] = silhouette.isRimVertex(v);
        }
        // A guard against runaway splitting: far more vertices than the surface needs at the shortest length
        // (bounded, since the derived length never asks for more than MAX_TRIANGLES).
        double shortest = adaptive ? CurvatureSizing.MIN_RATIO * length : field != null ? FIELD_MIN_RATIO * length : length;
        this.keepHalves = adaptive && withRim;
        this.maxVertices = Math.max(4 * input.vertexCount(), (int) (8 * area(input) / (0.433 * shortest * shortest)));
    }

    /**
     * The figure remeshed with {@code options}: closed, manifold and of the same genus as
     * {@code figure}, its rim on the figure's rim.
     */
    public static TriangleMesh remesh(TriangleMesh figure, RemeshOptions options) {
        return remesh(figure, options, null);
    }

    /**
     * The figure remeshed with {@code options}, and where {@code field} (may be null) asks for
     * shorter edges than the uniform length, at its length, down to {@link #FIELD_MIN_RATIO} of
     * the uniform one.
     */
    public static TriangleMesh remesh(TriangleMesh figure, RemeshOptions options, SizeField field) {
        double length = options.edgeLength() > 0 ? options.edgeLength() : targetEdgeLength(figure);
        int adaptive = options.edgeLength() > 0 || field != null ? 0 : options.triangles();
        TriangleMesh out = run(new IsotropicRemesher(figure, length, true, adaptive > 0, field), options, adaptive, figure);
        // The derived length can overshoot the budget: on a sliver of a stroke, the rim and the ban
        // on edges across it between rim vertices keep more vertices than its area asks for (and
        // the count falls more slowly than the length's square). Then again, longer in proportion,
        // a few times at most.
        for (int retry = 0; retry < RETRIES && options.edgeLength() <= 0 && out.triangleCount() > BUDGET; retry++) {
            length *= Math.sqrt((double) out.triangleCount() / RETRY_TRIANGLES);
            out = run(new IsotropicRemesher(figure, length, true, adaptive > 0, field), options, adaptive, figure);
        }
        return out;
    }

    /** The most triangles a figure remeshed at a derived length may have (the figure bound of docs/inflation.md). */
    static final int BUDGET = 15_000;
    /** What the second try at a longer length aims at, when the first went over {@link #BUDGET}. */
    static final int RETRY_TRIANGLES = 11_000;
    /** How many times the length is made longer to meet the budget. */
    static final int RETRIES = 4;

    /**
     * A closed surface that has no rim to keep (a joined figure, whose parts' rims are gone
     * into the union) remeshed at {@code options}' edge length, which must be given: closed,
     * manifold and of the same genus as {@code surface}, every vertex on it.
     */
    public static TriangleMesh remeshWithoutRim(TriangleMesh surface, RemeshOptions options) {
        return remeshWithoutRim(surface, surface, options, null);
    }

    /**
     * The same, projecting onto {@code target} (any triangles: the surface as it is to be, such
     * as a joined figure's parts where they are whole and the union's extraction where they
     * meet) instead of {@code surface}, and where {@code field} (may be null) asks for shorter
     * edges than the given length, at its length.
     */
    public static TriangleMesh remeshWithoutRim(TriangleMesh surface, TriangleMesh target, RemeshOptions options, SizeField field) {
        if (!(options.edgeLength() > 0)) {
            throw new IllegalArgumentException("a surface without a rim needs an edge length, not " + options.edgeLength());
        }
        return run(new IsotropicRemesher(surface, target, options.edgeLength(), false, false, field), options, 0, surface);
    }

    /**
     * The rounds; with a budget of {@code adaptive} triangles, every round from
     * {@link #FIRST_ADAPTIVE_ROUND} on sizes the edges from the curvature of the mesh the round
     * before left, which measures the figure's shape at the resolution reached so far.
     */
    private static TriangleMesh run(IsotropicRemesher r, RemeshOptions options, int adaptive, TriangleMesh figure) {
        for (int i = 0; i < options.iterations(); i++) {
            if (adaptive > 0 && i >= FIRST_ADAPTIVE_ROUND) {
                r.size = CurvatureSizing.sizes(r.mesh, r.length, adaptive, r.size);
            }
            if (r.field != null) {
                r.sizeFromField();
            }
            if (adaptive > 0 && r.silhouette != null && (i == 2 || i == 4)) {
                r.fairTheSurface(MeshQuality.volume(figure));
            }
            r.splitLongEdges();
            r.collapseShortEdges();
            r.equalizeValences();
            r.relaxAndProject();
        }
        VolumeFairing.fair(r.mesh, r.rim, options.fairingSteps(), MeshQuality.volume(figure));
        return FoldRepair.repair(r.mesh.toTriangleMesh());
    }

    /**
     * The shortest length a {@link SizeField} may ask for, as a fraction of the uniform one: a
     * thin tip's rounded end, not the figure, sets how short an edge it needs, and below this the
     * triangles it would take are better spent elsewhere.
     */
    static final double FIELD_MIN_RATIO = 0.2;

    /** Each vertex's target from the field, at its place as the last round left it, within the uniform length. */
    private void sizeFromField() {
        int slots = mesh.vertexSlots();
        if (size.length < slots) {
            size = Arrays.copyOf(size, slots);
        }
        double lo = FIELD_MIN_RATIO * length;
        for (int v = 0; v < slots; v++) {
            if (isHeld(v)) {
                size[v] = length; // not moved, and the field need not be asked (a seam's is a search)
            } else if (!mesh.isVertexDeleted(v)) {
                double wanted = field.at(mesh.x(v), mesh.y(v), mesh.z(v));
                size[v] = Double.isNaN(wanted) || wanted >= length ? length : Math.max(lo, wanted);
            }
        }
    }

    /**
     * The first round sized from the curvature: after the first surface fairing, so that the
     * curvature measured is the figure's and not the inflation's ribs (sized from the mesh of the
     * first round, the adaptive length refined the ribs and made them sharper).
     */
    static final int FIRST_ADAPTIVE_ROUND = 3;

    /**
     * After rounds 2 and 4 (of the default 8), the mesh is faired ({@link VolumeFairing},
     * {@link #SURFACE_FAIRING_STEPS} steps) and becomes the surface the later rounds project onto.
     * Projecting onto the inflated figure to the end copied its ribs and the creases where its
     * strips meet into every round; a finer mesh only resolved them sharper (twice the triangles
     * left the dihedral p99 where it was), while fairing the remeshed surface, which is regular
     * enough for the uniform Laplacian, takes them out and the next rounds keep them out. The
     * last rounds are left to settle the mesh on it (a third fairing at round 6 made one of the
     * seeded notched crowns cross itself).
     */
    /** Fairing steps each time the projection surface is renewed. */
    static final int SURFACE_FAIRING_STEPS = 10;

    /**
     * Fairs the mesh as it is and projects onto it from now on (the rim still projects onto the
     * stroke). Where the fairing turns a face by more than 45 degrees (at a deep notch or a thin
     * tip, where the Laplacian pulls the two sides of a crease towards each other), its corners
     * and their neighbours go back to where they were: the surface the later rounds follow must
     * not be crumpled there, or the remeshed figure would cross itself.
     */
    private void fairTheSurface(double volume) {
        double[] before = mesh.copyPositions();
        VolumeFairing.fair(mesh, heldForFairing(), SURFACE_FAIRING_STEPS, volume);
        boolean[] back = new boolean[mesh.vertexSlots()];
        int turned = 0;
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            mesh.faceCross(f, before, n0);
            mesh.faceCross(f, n1);
            double l0 = Vec3.length(n0), l1 = Vec3.length(n1);
            if (!(l1 > 0 && Vec3.dot(n0, n1) > Math.cos(Math.toRadians(45)) * l0 * l1)) {
                turned++;
                int h0 = mesh.faceHalfEdge(f), h = h0;
                do {
                    int v = mesh.origin(h);
                    int g0 = mesh.halfEdge(v), g = g0;
                    do {
                        back[mesh.target(g)] = true;
                        g = mesh.rotate(g);
                    } while (g != g0);
                    back[v] = true;
                    h = mesh.next(h);
                } while (h != h0);
            }
        }
        if (turned > 0) {
            double[] p = mesh.copyPositions();
            for (int v = 0; v < back.length; v++) {
                if (back[v]) {
                    System.arraycopy(before, 3 * v, p, 3 * v, 3);
                }
            }
            mesh.setPositions(p);
        }
        surface = new NearestSurface(mesh.toTriangleMesh(), length);
        Arrays.fill(lastTriangle, -1);
    }

    /**
     * The vertices the surface fairing holds still: the rim, and both ends of every edge whose
     * faces meet at more than 60 degrees. Such a fold (the cliff the chordal inflation raises
     * along a long straight stroke edge, a deep notch) is the inflation's own shape, not a rib;
     * smoothed, its two sides were pulled through each other.
     */
    private boolean[] heldForFairing() {
        boolean[] held = Arrays.copyOf(rim, mesh.vertexSlots());
        boolean[] fold = new boolean[held.length];
        double cosFold = Math.cos(Math.toRadians(60));
        for (int e = 0; e < mesh.halfEdgeSlots() / 2; e++) {
            int h = 2 * e;
            if (mesh.isHalfEdgeDeleted(h)) {
                continue;
            }
            mesh.faceCross(mesh.face(h), n0);
            mesh.faceCross(mesh.face(h ^ 1), n1);
            double l0 = Vec3.length(n0), l1 = Vec3.length(n1);
            if (!(Vec3.dot(n0, n1) > cosFold * l0 * l1)) {
                fold[mesh.origin(h)] = true;
                fold[mesh.target(h)] = true;
            }
        }
        // Two more rings held around each fold, so that the fairing's pull does not reach it.
        for (int ring = 0; ring < 2; ring++) {
            boolean[] grown = fold.clone();
            for (int v = 0; v < fold.length; v++) {
                if (fold[v] && !mesh.isVertexDeleted(v)) {
                    int g0 = mesh.halfEdge(v), g = g0;
                    do {
                        grown[mesh.target(g)] = true;
                        g = mesh.rotate(g);
                    } while (g != g0);
                }
            }
            fold = grown;
        }
        for (int v = 0; v < fold.length; v++) {
            held[v] |= fold[v];
        }
        return held;
    }

    /**
     * A remesher of {@code input} at edge length {@code length} that leaves the {@code held}
     * vertices, and every face of held vertices only, as they are; it has no rim and projects
     * onto {@code input} until {@link #projectOnto} gives it another surface.
     */
    static IsotropicRemesher confined(TriangleMesh input, double length, boolean[] held) {
        return confined(input, length, held, null);
    }

    /** The same, where {@code field} (may be null) asks for shorter edges than {@code length}, at its length. */
    static IsotropicRemesher confined(TriangleMesh input, double length, boolean[] held, SizeField field) {
        IsotropicRemesher r = new IsotropicRemesher(input, length, false, false, field);
        System.arraycopy(held, 0, r.held, 0, held.length);
        r.confined = true;
        return r;
    }

    /** One round: split, collapse, flip, relax and project. */
    void round() {
        if (field != null) {
            sizeFromField();
        }
        splitLongEdges();
        collapseShortEdges();
        equalizeValences();
        relaxAndProject();
    }

    /** Projects onto {@code target} from now on. */
    void projectOnto(TriangleMesh target) {
        surface = new NearestSurface(target, length);
        // The last triangles were another surface's: no use as first bounds on this one.
        Arrays.fill(lastTriangle, -1);
    }

    HalfEdgeMesh mesh() {
        return mesh;
    }

    /** Whether vertex slot v is held. */
    boolean isHeld(int v) {
        return v < held.length && held[v];
    }

    /** The input vertex that vertex slot v is, or was split from. */
    int source(int v) {
        return source[v];
    }

    /**
     * The edge length at which the figure gets about {@link #TARGET_TRIANGLES} equilateral
     * triangles (each of area sqrt(3) / 4 L^2) if its surface is {@link #SURFACE_PER_PLANAR_AREA}
     * times the area the stroke encloses (2 for a flat figure, 4 for a sphere). The enclosed area,
     * not the surface's, sets the size: the upper half is a height field over the stroke, so its
     * projected signed area is the stroke's area however much the inflation crumpled it, while a
     * crumpled surface's own area grows without bound and would make the target far too long.
     */
    public static double targetEdgeLength(TriangleMesh figure) {
        double planar = 0;
        for (int t = 0; t < figure.triangleCount(); t++) {
            int a = figure.corner(t, 0), b = figure.corner(t, 1), c = figure.corner(t, 2);
            if (figure.z(a) + figure.z(b) + figure.z(c) > 0) {
                planar += ((figure.x(b) - figure.x(a)) * (figure.y(c) - figure.y(a))
                        - (figure.y(b) - figure.y(a)) * (figure.x(c) - figure.x(a))) / 2;
            }
        }
        double fromStroke = Math.sqrt(SURFACE_PER_PLANAR_AREA * Math.abs(planar) / (Math.sqrt(3) / 4 * TARGET_TRIANGLES));
        // Never so short that the surface as it is would take more than MAX_TRIANGLES (a sliver of
        // a stroke encloses next to no area).
        double fromSurface = Math.sqrt(area(figure) / (Math.sqrt(3) / 4 * MAX_TRIANGLES));
        return Math.max(fromStroke, fromSurface);
    }

    /** The most triangles the derived target length allows the surface as inflated. */
    static final int MAX_TRIANGLES = 14_000;

    /** The assumed ratio of a figure's surface to the area its stroke encloses. */
    static final double SURFACE_PER_PLANAR_AREA = 3;

    // ---------------------------------------------------------------- split

    /**
     * Passes over the edges in index order, splitting each long one, until a pass splits none.
     * The first pass measures every edge; a later one only those the pass before split or passed
     * over at the rim, and the edges it made: a split moves no vertex and changes no other edge's
     * ends, so every other edge is as short as it was measured (the same splits, in the same order,
     * as measuring every edge on every pass).
     */
    private void splitLongEdges() {
        int[] list = new int[0], next = new int[64];
        int listed = -1; // every edge
        for (int pass = 0; pass < 8; pass++) {
            boolean any = false;
            int edges = mesh.halfEdgeSlots() / 2;
            int kept = 0;
            for (int i = 0; listed < 0 ? i < edges : i < listed; i++) {
                int e = listed < 0 ? i : list[i];
                int h = 2 * e;
                if (mesh.isHalfEdgeDeleted(h) || length2(h) <= high2(mesh.origin(h), mesh.target(h))) {
                    continue;
                }
                if (mesh.vertexCount() >= maxVertices) {
                    return;
                }
                int a = mesh.origin(h), b = mesh.target(h);
                if (held[a] || held[b]) {
                    continue; // held for the whole run: never split, so not measured again either
                }
                if (kept == next.length) {
                    next = Arrays.copyOf(next, 2 * kept);
                }
                next[kept++] = e;
                int c = mesh.target(mesh.next(h)), d = mesh.target(mesh.next(h ^ 1));
                boolean onRim = rim[a] && rim[b];
                if (onRim && (rim[c] || rim[d])) {
                    continue; // the new spokes would join two rim vertices off the rim (a split beside it may change that)
                }
                double[] m = {(mesh.x(a) + mesh.x(b)) / 2, (mesh.y(a) + mesh.y(b)) / 2, (mesh.z(a) + mesh.z(b)) / 2};
                if (onRim) {
                    silhouette.project(m, 0);
                }
                int v = mesh.split(h, m[0], m[1], m[2]);
                if (v >= rim.length) {
                    rim = Arrays.copyOf(rim, Math.max(v + 1, 2 * rim.length));
                }
                if (v >= size.length) {
                    size = Arrays.copyOf(size, Math.max(v + 1, 2 * size.length));
                }
                if (v >= lastTriangle.length) {
                    int old = lastTriangle.length;
                    lastTriangle = Arrays.copyOf(lastTriangle, Math.max(v + 1, 2 * old));
                    Arrays.fill(lastTriangle, old, lastTriangle.length, -1);
                }
                lastTriangle[v] = lastTriangle[a];
                if (v >= held.length) {
                    held = Arrays.copyOf(held, Math.max(v + 1, 2 * held.length));
                    source = Arrays.copyOf(source, Math.max(v + 1, 2 * source.length));
                }
                source[v] = source[a];
                rim[v] = onRim;
                size[v] = (size[a] + size[b]) / 2;
                any = true;
            }
            if (!any) {
                return;
            }
            int made = mesh.halfEdgeSlots() / 2;
            if (kept + made - edges > next.length) {
                next = Arrays.copyOf(next, kept + made - edges);
            }
            for (int e = edges; e < made; e++) {
                next[kept++] = e;
            }
            int[] swap = list;
            list = next;
            next = swap.length >= 64 ? swap : new int[64];
            listed = kept;
        }
    }

    // ---------------------------------------------------------------- collapse

    private void collapseShortEdges() {
        int edges = mesh.halfEdgeSlots() / 2;
        double[] to = new double[3];
        for (int e = 0; e < edges; e++) {
            int h = 2 * e;
            if (mesh.isHalfEdgeDeleted(h) || length2(h) >= low2(mesh.origin(h), mesh.target(h))
                    || held[mesh.origin(h)] || held[mesh.target(h)]) {
                continue;
            }
            // A rim vertex never leaves the rim: collapse the other end into it.
            int g = rim[mesh.origin(h)] && !rim[mesh.target(h)] ? h ^ 1 : h;
            if (!collapseOk(g, to) && !(rim[mesh.origin(g)] == rim[mesh.target(g)] && collapseOk(g ^= 1, to))) {
                continue;
            }
            int b = mesh.collapse(g);
            mesh.setPosition(b, to[0], to[1], to[2]);
        }
    }

    /** Whether collapsing g (a into b) is safe; writes where b goes into {@code to}. */
    private boolean collapseOk(int g, double[] to) {
        int a = mesh.origin(g), b = mesh.target(g);
        if (rim[a] && !rim[b]) {
            return false;
        }
        if (rim[b]) {
            to[0] = mesh.x(b);
            to[1] = mesh.y(b);
            to[2] = mesh.z(b);
        } else {
            to[0] = (mesh.x(a) + mesh.x(b)) / 2;
            to[1] = (mesh.y(a) + mesh.y(b)) / 2;
            to[2] = (mesh.z(a) + mesh.z(b)) / 2;
        }
        int c = mesh.target(mesh.next(g)), d = mesh.target(mesh.next(g ^ 1));
        for (int end = 0; end < 2; end++) {
            int v = end == 0 ? a : b;
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                int w = mesh.target(h);
                if (w != a && w != b) {
                    if (sq(mesh.x(w) - to[0]) + sq(mesh.y(w) - to[1]) + sq(mesh.z(w) - to[2]) > high2(b, w)) {
                        return false; // the collapse would make a long edge
                    }
                    if (end == 0 && rim[w] && rim[b] && !rim[a] && w != c && w != d && mesh.findHalfEdge(b, w) < 0) {
                        return false; // a new edge between two rim vertices off the rim
                    }
                }
                // Face (v, w, p) with v moved to `to`; the two faces on the collapsed edge vanish.
                int p = mesh.target(mesh.next(h)), other = end == 0 ? b : a;
                if (w != other && p != other && turnsOver(v, w, p, to)) {
                    return false;
                }
                h = mesh.rotate(h);
            } while (h != h0);
        }
        if (rim[a]) {
            // Along the rim the chord from b to a's other rim neighbour replaces a: keep it close.
            int h0 = mesh.halfEdge(a), h = h0;
            do {
                int w = mesh.target(h);
                if (w != b && rim[w] && distanceToSegment(a, b, w) > 0.15 * (size[a] + size[b]) / 2) {
                    return false;
                }
                h = mesh.rotate(h);
            } while (h != h0);
        }
        // The link condition last, the dearest check (a ring walk of b for each of a's neighbours);
        // all the checks are tests without side effects, so their order leaves the answer as it was.
        return mesh.isCollapseOk(g);
    }

    /**
     * Whether triangle (v, w, p), with v moved to {@code to}, turns by more than 60 degrees or
     * loses its area; in a confined remeshing also whether it becomes a sliver (twice its area
     * under {@link #SLIVER} of its longest edge squared, a smallest angle of about 3 degrees):
     * the fold repair that follows only unturns faces, so a collinear face would be left.
     */
    private boolean turnsOver(int v, int w, int p, double[] to) {
        cross(mesh.x(v), mesh.y(v), mesh.z(v), w, p, n0);
        cross(to[0], to[1], to[2], w, p, n1);
        double dot = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
        double l0 = Vec3.length(n0), l1 = Vec3.length(n1);
        if (!(l1 > 0 && dot > 0.5 * l0 * l1)) {
            return true;
        }
        if (!confined) {
            return false;
        }
        double wx = mesh.x(w), wy = mesh.y(w), wz = mesh.z(w), px = mesh.x(p), py = mesh.y(p), pz = mesh.z(p);
        double longest = Math.max(sq(to[0] - wx) + sq(to[1] - wy) + sq(to[2] - wz),
                Math.max(sq(to[0] - px) + sq(to[1] - py) + sq(to[2] - pz), sq(wx - px) + sq(wy - py) + sq(wz - pz)));
        return l1 < SLIVER * longest;
    }

    /** Twice a triangle's area over its longest edge squared below which a confined remeshing refuses to make it. */
    static final double SLIVER = 0.05;

    // ---------------------------------------------------------------- flip

    private void equalizeValences() {
        int edges = mesh.halfEdgeSlots() / 2;
        // Each vertex's valence, counted once and kept as the flips change it (a flip takes an edge
        // from a and b and gives one to c and d): walking the rings for every edge took an eighth
        // of the remeshing.
        int[] valence = new int[mesh.vertexSlots()];
        for (int v = 0; v < valence.length; v++) {
            valence[v] = mesh.isVertexDeleted(v) ? 0 : mesh.valence(v);
        }
        for (int e = 0; e < edges; e++) {
            int h = 2 * e;
            if (mesh.isHalfEdgeDeleted(h)) {
                continue;
            }
            int a = mesh.origin(h), b = mesh.target(h);
            int c = mesh.target(mesh.next(h)), d = mesh.target(mesh.next(h ^ 1));
            if (rim[a] && rim[b] || rim[c] && rim[d] || held[a] || held[b]) {
                continue; // a rim edge stays; a new edge must not join two rim vertices; a held face stays
            }
            int va = valence[a], vb = valence[b], vc = valence[c], vd = valence[d];
            int before = sq(va - 6) + sq(vb - 6) + sq(vc - 6) + sq(vd - 6);
            int after = sq(va - 7) + sq(vb - 7) + sq(vc - 5) + sq(vd - 5);
            if (after < before && mesh.isFlipOk(h) && flipKeepsShape(a, b, c, d)) {
                mesh.flip(h);
                valence[a]--;
                valence[b]--;
                valence[c]++;
                valence[d]++;
            }
        }
    }

    /**
     * Whether replacing a-b by c-d (triangles (a, b, c), (b, a, d) becoming (a, d, c), (b, c, d))
     * is safe: the two triangles lie nearly in one plane (no flip across a crease) and the new
     * ones face the same way with positive area.
     */
    private boolean flipKeepsShape(int a, int b, int c, int d) {
        cross(a, b, c, n0);
        cross(b, a, d, n1);
        cross(a, d, c, m0);
        cross(b, c, d, m1);
        double l0 = Vec3.length(n0), l1 = Vec3.length(n1), k0 = Vec3.length(m0), k1 = Vec3.length(m1);
        if (!(l0 > 0 && l1 > 0 && k0 > 0 && k1 > 0)) {
            return false;
        }
        if (confined && (k0 < SLIVER * longest2(a, d, c) || k1 < SLIVER * longest2(b, c, d))) {
            return false; // a sliver, which the fold repair after (it unturns faces only) would leave
        }
        double sx = n0[0] / l0 + n1[0] / l1, sy = n0[1] / l0 + n1[1] / l1, sz = n0[2] / l0 + n1[2] / l1;
        double crease = (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2]) / (l0 * l1);
        return crease > Math.cos(Math.toRadians(30))
                && (m0[0] * sx + m0[1] * sy + m0[2] * sz) > 0 && (m1[0] * sx + m1[1] * sy + m1[2] * sz) > 0;
    }

    // ---------------------------------------------------------------- relax and project

    private void relaxAndProject() {
        int slots = mesh.vertexSlots();
        double[] target = new double[3 * slots];
        double[] normal = new double[3];
        for (int v = 0; v < slots; v++) {
            if (mesh.isVertexDeleted(v) || held[v]) {
                continue;
            }
            if (rim[v]) {
                rimTarget(v, target);
            } else {
                tangentialTarget(v, target, normal);
            }
        }
        for (int v = 0; v < slots; v++) {
            if (mesh.isVertexDeleted(v) || held[v]) {
                continue;
            }
            if (rim[v]) {
                silhouette.project(target, 3 * v);
            } else {
                lastTriangle[v] = surface.project(target, 3 * v, lastTriangle[v]);
            }
            // A vertex stays on its half: at a thin tip the nearest point of the surface may lie on
            // the other sheet, and a vertex that jumped there would take its faces through the figure.
            boolean sameHalf = !keepHalves || rim[v] || target[3 * v + 2] * mesh.z(v) > 0;
            if (sameHalf && movePreservesFaces(v, target, 3 * v)) {
                mesh.setPosition(v, target[3 * v], target[3 * v + 1], target[3 * v + 2]);
            }
        }
    }

    /** The area-weighted centroid of v's triangles, moved into v's tangent plane. */
    private void tangentialTarget(int v, double[] out, double[] normal) {
        double cx = 0, cy = 0, cz = 0, total = 0;
        normal[0] = normal[1] = normal[2] = 0;
        int h0 = mesh.halfEdge(v), h = h0;
        do {
            int w = mesh.target(h), p = mesh.target(mesh.next(h));
            cross(v, w, p, n0);
            double area = Vec3.length(n0);
            cx += area * (mesh.x(v) + mesh.x(w) + mesh.x(p)) / 3;
            cy += area * (mesh.y(v) + mesh.y(w) + mesh.y(p)) / 3;
            cz += area * (mesh.z(v) + mesh.z(w) + mesh.z(p)) / 3;
            total += area;
            normal[0] += n0[0];
            normal[1] += n0[1];
            normal[2] += n0[2];
            h = mesh.rotate(h);
        } while (h != h0);
        double x = mesh.x(v), y = mesh.y(v), z = mesh.z(v);
        double len = Vec3.length(normal);
        if (!(total > 0) || !(len > 0)) {
            out[3 * v] = x;
            out[3 * v + 1] = y;
            out[3 * v + 2] = z;
            return;
        }
        double dx = cx / total - x, dy = cy / total - y, dz = cz / total - z;
        double nx = normal[0] / len, ny = normal[1] / len, nz = normal[2] / len;
        double along = dx * nx + dy * ny + dz * nz;
        out[3 * v] = x + dx - along * nx;
        out[3 * v + 1] = y + dy - along * ny;
        out[3 * v + 2] = z + dz - along * nz;
    }

    /** Half-way towards the midpoint of v's two rim neighbours (projected onto the rim afterwards). */
    private void rimTarget(int v, double[] out) {
        double sx = 0, sy = 0;
        int count = 0;
        int h0 = mesh.halfEdge(v), h = h0;
        do {
            int w = mesh.target(h);
            if (rim[w]) {
                sx += mesh.x(w);
                sy += mesh.y(w);
                count++;
            }
            h = mesh.rotate(h);
        } while (h != h0);
        double x = mesh.x(v), y = mesh.y(v);
        out[3 * v] = count == 2 ? (x + sx / 2) / 2 : x;
        out[3 * v + 1] = count == 2 ? (y + sy / 2) / 2 : y;
        out[3 * v + 2] = 0;
    }

    /** Whether moving v to {@code xyz[at..]} keeps every triangle around it within 60 degrees of its normal. */
    private boolean movePreservesFaces(int v, double[] xyz, int at) {
        double[] to = {xyz[at], xyz[at + 1], xyz[at + 2]};
        int h0 = mesh.halfEdge(v), h = h0;
        do {
            int w = mesh.target(h), p = mesh.target(mesh.next(h));
            if (turnsOver(v, w, p, to)) {
                return false;
            }
            h = mesh.rotate(h);
        } while (h != h0);
        return true;
    }

    // ---------------------------------------------------------------- small geometry

    /** The squared length above which edge a-b is split: 4/3 of its target. */
    private double high2(int a, int b) {
        return sq(2.0 / 3 * (size[a] + size[b]));
    }

    /** The squared length below which edge a-b is collapsed: 4/5 of its target. */
    private double low2(int a, int b) {
        return sq(2.0 / 5 * (size[a] + size[b]));
    }

    private double length2(int h) {
        return distance2(mesh.origin(h), mesh.target(h));
    }

    /** The longest squared edge of triangle (a, b, c). */
    private double longest2(int a, int b, int c) {
        return Math.max(distance2(a, b), Math.max(distance2(b, c), distance2(c, a)));
    }

    private double distance2(int a, int b) {
        return sq(mesh.x(a) - mesh.x(b)) + sq(mesh.y(a) - mesh.y(b)) + sq(mesh.z(a) - mesh.z(b));
    }

    /** The distance from vertex a to the segment b-w. */
    private double distanceToSegment(int a, int b, int w) {
        double[] p = {mesh.x(b), mesh.y(b), mesh.z(b), mesh.x(w), mesh.y(w), mesh.z(w)};
        double[] out = new double[3];
        return Math.sqrt(Segments.closest(p, 0, 3, new double[] {mesh.x(a), mesh.y(a), mesh.z(a)}, out));
    }

    private void cross(int a, int b, int c, double[] out) {
        cross(mesh.x(a), mesh.y(a), mesh.z(a), b, c, out);
    }

    /** (b - a) x (c - a) with a given by its coordinates. */
    private void cross(double ax, double ay, double az, int b, int c, double[] out) {
        Vec3.triangleCross(ax, ay, az, mesh.x(b), mesh.y(b), mesh.z(b), mesh.x(c), mesh.y(c), mesh.z(c), out);
    }

    private static double sq(double x) {
        return x * x;
    }

    private static int sq(int x) {
        return x * x;
    }

    private static double area(TriangleMesh m) {
        double sum = 0;
        double[] n = new double[3];
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
            Vec3.triangleCross(m.x(a), m.y(a), m.z(a), m.x(b), m.y(b), m.z(b), m.x(c), m.y(c), m.z(c), n);
            sum += Vec3.length(n) / 2;
        }
        return sum;
    }
}
