package org.teddyx.geometry.triangulation;

import java.util.Arrays;
import java.util.List;
import org.teddyx.geometry.predicates.Predicates;

/**
 * The divide-and-conquer Delaunay triangulation of a point set, as the thesis describes it
 * (Section II, after [7]) and as L. Guibas and J. Stolfi give it ("Primitives for the
 * manipulation of general subdivisions and the computation of Voronoi diagrams", ACM TOG 4(2),
 * 1985): sort the points by x, then y; halve them (the odd point going left) until each subset
 * has two or three points; join those by edges; merge neighbouring subsets from the lowest
 * common tangent (the base edge) upward, choosing each time between the left and right
 * candidates that make an angle under 180 degrees with the base edge, deleting candidate edges
 * whose circumcircle test fails.
 *
 * <p>Edges are stored as pairs of half-edges in flat arrays (the twin of e is e ^ 1) with each
 * half-edge's counter-clockwise successor and predecessor about its origin; a face is walked by
 * {@code lnext(e) = oprev(twin(e))}, so the dual half of the quad-edge structure is not needed.
 * One instance is reused for every convex piece of a stroke.
 */
final class DelaunayDivideAndConquer {
    private double[] x;
    private double[] y;
    private int[] points;
    private int[] origin = new int[64];
    private int[] onext = new int[64];
    private int[] oprev = new int[64];
    private int edges;
    private int free = -1;
    /** Where the steps go when a trace is asked for (thesis Illustrations 5-14); null otherwise. */
    private List<DelaunayStep> trace;

    /**
     * Appends the Delaunay triangles of the given points to {@code out}, three vertex indices per
     * triangle, counter-clockwise (positive {@link Predicates#orient2d}). The points must be
     * distinct; collinear points give no triangle.
     */
    void triangulate(double[] xs, double[] ys, int[] vertices, IntList out) {
        triangulate(xs, ys, vertices, out, null);
    }

    /**
     * The same, recording every step into {@code steps} when it is not null; returns the points
     * in the order the algorithm sorted them.
     */
    int[] triangulate(double[] xs, double[] ys, int[] vertices, IntList out, List<DelaunayStep> steps) {
        trace = steps;
        try {
            return run(xs, ys, vertices, out);
        } finally {
            trace = null;
        }
    }

    private int[] run(double[] xs, double[] ys, int[] vertices, IntList out) {
        int n = vertices.length;
        if (n < 3) {
            return vertices.clone();
        }
        if (n == 3) {
            if (trace != null) {
                points = vertices.clone();
                x = xs;
                y = ys;
                sortByXThenY(points, new int[3]);
                trace.add(new DelaunayStep.Joined(0, 3, new int[] {vertices[0], vertices[1], vertices[1], vertices[2], vertices[2], vertices[0]}));
            }
            int o = Predicates.orient2d(xs[vertices[0]], ys[vertices[0]], xs[vertices[1]], ys[vertices[1]],
                    xs[vertices[2]], ys[vertices[2]]);
            if (o != 0) {
                out.add(vertices[0]);
                out.add(o > 0 ? vertices[1] : vertices[2]);
                out.add(o > 0 ? vertices[2] : vertices[1]);
            }
            return trace != null ? points.clone() : vertices.clone();
        }
        buildAll(xs, ys, vertices);
        collectTriangles(out);
        return points.clone();
    }

    // ---- recursion ------------------------------------------------------------------------

    /** Triangulates points[lo, hi); returns the hull edges (leftmost ccw out, rightmost cw out) packed. */
    private long build(int lo, int hi) {
        int n = hi - lo;
        if (n == 2) {
            int a = makeEdge(points[lo], points[lo + 1]);
            if (trace != null) {
                trace.add(new DelaunayStep.Joined(lo, hi, liveEdges()));
            }
            return pack(a, a ^ 1);
        }
        if (n == 3) {
            long hull = triangle(lo);
            if (trace != null) {
                trace.add(new DelaunayStep.Joined(lo, hi, liveEdges()));
            }
            return hull;
        }
        int mid = lo + (n + 1) / 2;  // the odd point goes to the left subset
        if (trace != null) {
            trace.add(new DelaunayStep.Divided(lo, mid, hi, liveEdges()));
        }
        long left = build(lo, mid);
        long right = build(mid, hi);
        long hull = merge(first(left), second(left), first(right), second(right), lo, mid, hi);
        if (trace != null) {
            trace.add(new DelaunayStep.Merged(lo, mid, hi, liveEdges()));
        }
        return hull;
    }

    /** Joins points[lo, lo + 3) into a triangle (or a chain when they are collinear). */
    private long triangle(int lo) {
        int s1 = points[lo], s2 = points[lo + 1], s3 = points[lo + 2];
        int a = makeEdge(s1, s2);
        int b = makeEdge(s2, s3);
        splice(a ^ 1, b);
        int o = orient(s1, s2, s3);
        if (o > 0) {
            connect(b, a);
            return pack(a, b ^ 1);
        } else if (o < 0) {
            int c = connect(b, a);
            return pack(c ^ 1, c);
        }
        return pack(a, b ^ 1);
    }

    private long merge(int ldo, int ldi, int rdi, int rdo, int lo, int mid, int hi) {
        // Lower common tangent of the two hulls.
        while (true) {
            if (leftOf(org(rdi), ldi)) {
                ldi = lnext(ldi);
            } else if (rightOf(org(ldi), rdi)) {
                rdi = rprev(rdi);
            } else {
                break;
            }
        }
        // basel runs from the right base point to the left one.
        int basel = connect(rdi ^ 1, ldi);
        if (org(ldi) == org(ldo)) {
            ldo = basel ^ 1;
        }
        if (org(rdi) == org(rdo)) {
            rdo = basel;
        }
        while (true) {
            if (trace != null) {
                trace.add(new DelaunayStep.BaseEdge(lo, mid, hi, dest(basel), org(basel), candidates(onext[basel ^ 1], basel, true),
                        candidates(oprev[basel], basel, false), liveEdges()));
            }
            int lcand = prune(onext[basel ^ 1], basel, true);
            int rcand = prune(oprev[basel], basel, false);
            boolean lValid = valid(lcand, basel), rValid = valid(rcand, basel);
            if (!lValid && !rValid) {
                break;
            }
            int leftBase = dest(basel), rightBase = org(basel);
            boolean takeRight = !lValid || (rValid && Predicates.incircle(x[dest(lcand)], y[dest(lcand)], x[org(lcand)],
                    y[org(lcand)], x[org(rcand)], y[org(rcand)], x[dest(rcand)], y[dest(rcand)]) > 0);
            if (takeRight) {
                basel = connect(rcand, basel ^ 1);
            } else {
                basel = connect(basel ^ 1, lcand ^ 1);
            }
            if (trace != null) {
                trace.add(new DelaunayStep.NewBase(leftBase, rightBase, lValid ? dest(lcand) : -1, rValid ? dest(rcand) : -1,
                        !takeRight, liveEdges()));
            }
        }
        return pack(ldo, rdo);
    }

    /**
     * One side's candidate after its circumcircle tests: while the circle through the base edge
     * and the candidate holds the next candidate (the next edge about the base point: counter-
     * clockwise on the left, clockwise on the right), the candidate's edge is not Delaunay and goes.
     */
    private int prune(int cand, int basel, boolean left) {
        if (!valid(cand, basel)) {
            return cand;
        }
        while (true) {
            int next = left ? onext[cand] : oprev[cand];
            boolean inside = Predicates.incircle(x[dest(basel)], y[dest(basel)], x[org(basel)], y[org(basel)],
                    x[dest(cand)], y[dest(cand)], x[dest(next)], y[dest(next)]) > 0;
            if (trace != null) {
                trace.add(new DelaunayStep.CircumcircleTest(dest(basel), org(basel), left, dest(cand), dest(next), inside, liveEdges()));
            }
            if (!inside) {
                return cand;
            }
            int from = org(cand), to = dest(cand);
            deleteEdge(cand);
            if (trace != null) {
                trace.add(new DelaunayStep.EdgeDeleted(from, to, left, liveEdges()));
            }
            cand = next;
        }
    }

    /**
     * The candidates of one side for the trace, in the order of their angle with the base edge:
     * the far ends of the edges about that side's base point, turning away from the base edge
     * while they lie above it.
     */
    private int[] candidates(int first, int basel, boolean left) {
        IntList found = new IntList(8);
        int e = first;
        while (valid(e, basel) && found.size() < edges) {
            found.add(dest(e));
            e = left ? onext[e] : oprev[e];
            if (e == first) {
                break;
            }
        }
        return found.toArray();
    }

    /** Every edge alive now, two vertex indices each, for the trace. */
    private int[] liveEdges() {
        IntList out = new IntList(edges);
        for (int e = 0; e < edges; e += 2) {
            if (origin[e] >= 0) {
                out.add(origin[e]);
                out.add(origin[e + 1]);
            }
        }
        return out.toArray();
    }

    /** A candidate is valid when its far end lies strictly above (to the right of) the base edge. */
    private boolean valid(int e, int basel) {
        return rightOf(dest(e), basel);
    }

    // ---- edge algebra -----------------------------------------------------------------------

    private int makeEdge(int a, int b) {
        int e;
        if (free >= 0) {
            e = free;
            free = onext[free];
        } else {
            ensure(edges + 2);
            e = edges;
            edges += 2;
        }
        origin[e] = a;
        origin[e ^ 1] = b;
        onext[e] = e;
        oprev[e] = e;
        onext[e ^ 1] = e ^ 1;
        oprev[e ^ 1] = e ^ 1;
        return e;
    }

    /** Guibas-Stolfi Splice on the primal rings: exchanges the successors of a and b about their origin. */
    private void splice(int a, int b) {
        int an = onext[a], bn = onext[b];
        onext[a] = bn;
        onext[b] = an;
        oprev[bn] = a;
        oprev[an] = b;
    }

    /** A new edge from the destination of a to the origin of b, with a's left face split. */
    private int connect(int a, int b) {
        int e = makeEdge(dest(a), org(b));
        splice(e, lnext(a));
        splice(e ^ 1, b);
        return e;
    }

    private void deleteEdge(int e) {
        splice(e, oprev[e]);
        splice(e ^ 1, oprev[e ^ 1]);
        int pair = e & ~1;
        origin[pair] = -1;
        origin[pair | 1] = -1;
        onext[pair] = free;
        free = pair;
    }

    private int org(int e) {
        return origin[e];
    }

    private int dest(int e) {
        return origin[e ^ 1];
    }

    private int lnext(int e) {
        return oprev[e ^ 1];
    }

    private int rprev(int e) {
        return onext[e ^ 1];
    }

    private boolean leftOf(int p, int e) {
        return orient(p, org(e), dest(e)) > 0;
    }

    private boolean rightOf(int p, int e) {
        return orient(p, dest(e), org(e)) > 0;
    }

    private int orient(int a, int b, int c) {
        return Predicates.orient2d(x[a], y[a], x[b], y[b], x[c], y[c]);
    }

    /**
     * Numbers the triangles of the edge structure, in the order of their lowest half-edge, and
     * returns how many there are. Once the structure is built only {@code origin} and
     * {@code oprev} (which gives {@code lnext}) are read, so {@code onext}'s storage holds, for
     * each half-edge, its corner slot {@code 3t + i} (triangle t, corner i: the half-edge runs
     * from corner i to corner i + 1) instead of a new array: -1 not yet visited (or deleted),
     * -2 on the outer face, a larger face or a degenerate one.
     */
    private int numberTriangles() {
        int[] slot = onext;
        Arrays.fill(slot, 0, edges, -1);
        int count = 0;
        for (int e = 0; e < edges; e++) {
            if (slot[e] != -1 || origin[e] < 0) {
                continue;
            }
            int e1 = lnext(e), e2 = lnext(e1);
            if (lnext(e2) == e) {
                if (orient(org(e), org(e1), org(e2)) > 0) {
                    slot[e] = 3 * count;
                    slot[e1] = 3 * count + 1;
                    slot[e2] = 3 * count + 2;
                    count++;
                } else {
                    slot[e] = slot[e1] = slot[e2] = -2;
                }
            } else {
                // The outer face (or a larger face): walk it once so it is not visited again.
                int f = e;
                do {
                    slot[f] = -2;
                    f = lnext(f);
                } while (f != e);
            }
        }
        return count;
    }

    /**
     * The triangles' corners, three per triangle in the order {@link #numberTriangles} numbered
     * them: one scan over the half-edges, each writing its origin into its slot.
     */
    private int[] corners(int count) {
        int[] slot = onext;
        int[] corners = new int[3 * count];
        for (int e = 0; e < edges; e++) {
            if (slot[e] >= 0) {
                corners[slot[e]] = origin[e];
            }
        }
        return corners;
    }

    /** Appends the triangles to {@code out}, three corners each, corner i's edge running to corner i + 1. */
    private void collectTriangles(IntList out) {
        for (int v : corners(numberTriangles())) {
            out.add(v);
        }
    }

    /** The triangles and their neighbours, each in an array of exactly their size. */
    record Mesh(int[] triangles, int[] neighbors) { }

    /**
     * The triangles as {@link #collectTriangles(IntList)} lists them, and the triangle across each
     * of their edges ({@link TriangleAdjacency}'s layout, -1 on the hull), read off the edge
     * structure instead of being searched for again: the triangle across a half-edge is its
     * twin's.
     */
    private Mesh collectMesh() {
        int count = numberTriangles();
        int[] slot = onext;
        int[] across = new int[3 * count];
        for (int e = 0; e < edges; e++) {
            if (slot[e] >= 0) {
                int twin = slot[e ^ 1];
                across[slot[e]] = twin >= 0 ? twin / 3 : -1;
            }
        }
        return new Mesh(corners(count), across);
    }

    /**
     * The Delaunay triangles of all the given points (distinct, {@code xs[i], ys[i]} for every i),
     * as {@link #triangulate(double[], double[], int[], IntList)} lists them, with their neighbours.
     */
    Mesh triangulateAll(double[] xs, double[] ys) {
        int n = xs.length;
        int[] every = new int[n];
        for (int i = 0; i < n; i++) {
            every[i] = i;
        }
        if (n <= 3) {
            IntList out = new IntList(3);
            triangulate(xs, ys, every, out);
            int[] t = out.toArray();
            return new Mesh(t, TriangleAdjacency.neighbors(t));
        }
        sortAndBuild(xs, ys, every);
        return collectMesh();
    }

    /** Sorts the points and builds their Delaunay triangulation in the edge structure. */
    private void buildAll(double[] xs, double[] ys, int[] vertices) {
        sortAndBuild(xs, ys, vertices.clone());
    }

    /** The same on an array of vertices it may reorder. */
    private void sortAndBuild(double[] xs, double[] ys, int[] vertices) {
        x = xs;
        y = ys;
        points = vertices;
        edges = 0;
        free = -1;
        // At most 3n - 6 edges: 6n half-edges. oprev is free until the build: the sort's buffer.
        ensure(6 * vertices.length + 8);
        sortByXThenY(points, oprev);
        build(0, vertices.length);
    }

    private void ensure(int size) {
        if (size > origin.length) {
            int cap = Math.max(size, origin.length * 2);
            origin = Arrays.copyOf(origin, cap);
            onext = Arrays.copyOf(onext, cap);
            oprev = Arrays.copyOf(oprev, cap);
        }
    }

    private static long pack(int a, int b) {
        return ((long) a << 32) | (b & 0xffffffffL);
    }

    private static int first(long p) {
        return (int) (p >>> 32);
    }

    private static int second(long p) {
        return (int) p;
    }

    /** Sorts vertex indices by x, then y (merge sort on ints: no boxing). */
    private void sortByXThenY(int[] a, int[] tmp) {
        mergeSort(a, tmp, 0, a.length);
    }

    private void mergeSort(int[] a, int[] tmp, int lo, int hi) {
        if (hi - lo <= 16) {
            for (int i = lo + 1; i < hi; i++) {
                int v = a[i];
                int j = i - 1;
                while (j >= lo && less(v, a[j])) {
                    a[j + 1] = a[j];
                    j--;
                }
                a[j + 1] = v;
            }
            return;
        }
        int mid = (lo + hi) >>> 1;
        mergeSort(a, tmp, lo, mid);
        mergeSort(a, tmp, mid, hi);
        if (!less(a[mid], a[mid - 1])) {
            return;
        }
        System.arraycopy(a, lo, tmp, lo, hi - lo);
        int i = lo, j = mid;
        for (int k = lo; k < hi; k++) {
            if (j >= hi || (i < mid && !less(tmp[j], tmp[i]))) {
                a[k] = tmp[i++];
            } else {
                a[k] = tmp[j++];
            }
        }
    }

    private boolean less(int a, int b) {
        return x[a] < x[b] || (x[a] == x[b] && y[a] < y[b]);
    }
}
