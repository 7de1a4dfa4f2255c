package org.teddyx.geometry.triangulation;

import org.teddyx.geometry.predicates.Predicates;

/**
 * The exact constrained Delaunay triangulation of a simple polygon in O(n log n) expected time,
 * the route Shewchuk's Triangle takes: the divide-and-conquer Delaunay triangulation of all the
 * polygon's points ({@link DelaunayDivideAndConquer}), then each polygon edge missing from it is
 * recovered by removing the triangles it crosses and filling the two cavities on either side of
 * it with their own constrained Delaunay triangles (M. V. Anglada, "An improved incremental
 * algorithm for constructing restricted Delaunay triangulations", Computers and Graphics 21(2),
 * 1997), and finally the triangles outside the polygon are dropped.
 *
 * <p>It gives the same triangulation as Lawson-flipping the thesis's approximate CDT (both are
 * the unique CDT when no four points of a quadrilateral are cocircular), without the thesis's
 * walk, whose cost grows with the depth of the stroke's concavities.
 */
final class ConstrainedDelaunay {
    private final double[] x;
    private final double[] y;
    private final int n;
    /** The polygon's points are the first m; the rest are points inside it (Steiner points). */
    private final int m;
    private final int[] tri;
    private final int[] nbr;
    private final int[] vertexTriangle;
    private final int[] removedStamp;
    private int stamp;
    private final IntList crossed = new IntList(16);
    private final IntList left = new IntList(16);
    private final IntList right = new IntList(16);
    private final IntList fresh = new IntList(48);
    /** The cavity's outer edges, seen from inside, and the triangles beyond them (-1: none). */
    private final CavityEdges outside = new CavityEdges();
    /** The refilled cavity's edges and their corner indices. */
    private final CavityEdges inside = new CavityEdges();

    private ConstrainedDelaunay(double[] x, double[] y, int polygonPoints) {
        this.x = x;
        this.y = y;
        this.n = x.length;
        this.m = polygonPoints;
        DelaunayDivideAndConquer.Mesh delaunay = new DelaunayDivideAndConquer().triangulateAll(x, y);
        tri = delaunay.triangles();
        nbr = delaunay.neighbors();
        vertexTriangle = new int[n];
        for (int c = 0; c < tri.length; c++) {
            vertexTriangle[tri[c]] = c / 3;
        }
        removedStamp = new int[tri.length / 3];
    }

    /**
     * The CDT of the simple polygon with the given vertices in order.
     *
     * @param convexSign the sign of orient2d at a convex vertex (+1 when the polygon runs
     *        counter-clockwise in x-right, y-up terms)
     * @return counter-clockwise triangles, three point indices each
     */
    static int[] triangulate(double[] x, double[] y, int convexSign) {
        return triangulate(x, y, x.length, convexSign);
    }

    /**
     * The CDT of the simple polygon whose vertices are the first {@code polygonPoints} points, in
     * order, with the remaining points (strictly inside it, distinct) as vertices too.
     */
    static int[] triangulate(double[] x, double[] y, int polygonPoints, int convexSign) {
        ConstrainedDelaunay cdt = new ConstrainedDelaunay(x, y, polygonPoints);
        for (int i = 0; i < cdt.m; i++) {
            cdt.recover(i, (i + 1) % cdt.m);
        }
        return cdt.interior(convexSign);
    }

    /** Makes a-b an edge of the triangulation. */
    private void recover(int a, int b) {
        int start = findCrossing(a, b);
        if (start < 0) {
            return;  // already an edge
        }
        stamp++;
        crossed.clear();
        left.clear();
        right.clear();
        left.add(a);
        right.add(a);
        // Walk from a to b through the triangles the segment crosses, noting the vertices on
        // each side (R. Shewchuk's and Anglada's cavity walk).
        int t = start;
        int ca = cornerOf(t, a);
        int l = tri[3 * t + (ca + 2) % 3], r = tri[3 * t + (ca + 1) % 3];
        left.add(l);
        right.add(r);
        crossed.add(t);
        removedStamp[t] = stamp;
        while (true) {
            int across = 3 * t + edgeCorner(t, r, l);
            int u = nbr[across];
            if (u < 0) {
                throw new IllegalStateException("segment " + a + "-" + b + " leaves the triangulation: the polygon is not simple");
            }
            crossed.add(u);
            removedStamp[u] = stamp;
            int apex = apex(u, l, r);
            if (apex == b) {
                break;
            }
            int side = orient(a, b, apex);
            if (side > 0) {
                l = apex;
                left.add(l);
            } else if (side < 0) {
                r = apex;
                right.add(r);
            } else {
                throw new IllegalStateException("point " + apex + " (" + x[apex] + ", " + y[apex] + ") lies on polygon edge "
                        + a + "-" + b + ": the polygon is not simple");
            }
            t = u;
        }
        left.add(b);
        right.add(b);
        retriangulate();
    }

    /** The triangle at a whose angle b lies strictly inside, or -1 when a-b is already an edge. */
    private int findCrossing(int a, int b) {
        int t = vertexTriangle[a];
        // Turn clockwise about a as far as the hull allows (or once round), then sweep counter-clockwise.
        int first = t;
        while (true) {
            int c = cornerOf(t, a);
            int cw = nbr[3 * t + c];  // across edge a -> next corner
            if (cw < 0 || cw == first) {
                break;
            }
            t = cw;
        }
        int begin = t;
        // Most polygon edges are Delaunay edges already: look for b among a's neighbours first,
        // with no predicate, before sweeping for the triangle the segment leaves a through
        // (when a-b is an edge no triangle at a holds b strictly inside its angle, so the answer
        // does not depend on the order of the two sweeps).
        do {
            int c = cornerOf(t, a);
            if (tri[3 * t + (c + 1) % 3] == b || tri[3 * t + (c + 2) % 3] == b) {
                return -1;
            }
            t = nbr[3 * t + (c + 2) % 3];  // across edge previous corner -> a: counter-clockwise
        } while (t >= 0 && t != begin);
        t = begin;
        do {
            int c = cornerOf(t, a);
            int p = tri[3 * t + (c + 1) % 3], q = tri[3 * t + (c + 2) % 3];
            if (orient(a, p, b) > 0 && orient(a, q, b) < 0) {
                return t;
            }
            t = nbr[3 * t + (c + 2) % 3];
        } while (t >= 0 && t != begin);
        throw new IllegalStateException("no triangle at point " + a + " faces point " + b);
    }

    /** Replaces the crossed triangles by the CDTs of the two cavities on either side of the new edge. */
    private void retriangulate() {
        // The cavity's outer edges and the triangles beyond them, by directed edge seen from inside.
        outside.clear(3 * crossed.size());
        for (int k = 0; k < crossed.size(); k++) {
            int t = crossed.get(k);
            for (int i = 0; i < 3; i++) {
                int o = nbr[3 * t + i];
                if (o < 0 || removedStamp[o] != stamp) {
                    outside.put(tri[3 * t + i], tri[3 * t + (i + 1) % 3], o);
                }
            }
        }
        fresh.clear();
        fill(left, 0, left.size() - 1);
        fill(right, 0, right.size() - 1);
        if (fresh.size() != 3 * crossed.size()) {
            throw new IllegalStateException("cavity of " + crossed.size() + " triangles refilled with " + fresh.size() / 3);
        }
        inside.clear(3 * crossed.size());
        for (int k = 0; k < crossed.size(); k++) {
            int t = crossed.get(k);
            for (int i = 0; i < 3; i++) {
                tri[3 * t + i] = fresh.get(3 * k + i);
                vertexTriangle[tri[3 * t + i]] = t;
            }
            for (int i = 0; i < 3; i++) {
                inside.put(tri[3 * t + i], tri[3 * t + (i + 1) % 3], 3 * t + i);
            }
        }
        for (int k = 0; k < crossed.size(); k++) {
            int t = crossed.get(k);
            for (int i = 0; i < 3; i++) {
                int u = tri[3 * t + i], v = tri[3 * t + (i + 1) % 3];
                int twin = inside.get(v, u);
                if (twin != CavityEdges.ABSENT) {
                    nbr[3 * t + i] = twin / 3;
                    continue;
                }
                int o = outside.get(u, v);
                if (o == CavityEdges.ABSENT) {
                    throw new IllegalStateException("edge " + u + "-" + v + " of a refilled cavity has no counterpart");
                }
                nbr[3 * t + i] = o;
                if (o >= 0) {
                    nbr[3 * o + edgeCorner(o, v, u)] = t;
                }
            }
        }
    }

    /**
     * Triangulates the pseudo-polygon chain[lo .. hi] on the base chain[lo]-chain[hi]: the apex is
     * the chain vertex whose circle with the base holds no other (Anglada), then both sides recurse.
     */
    private void fill(IntList chain, int lo, int hi) {
        if (hi - lo < 2) {
            return;
        }
        int a = chain.get(lo), b = chain.get(hi);
        int c = lo + 1;
        for (int j = lo + 2; j < hi; j++) {
            int vc = chain.get(c), vj = chain.get(j);
            int o = orient(a, b, vc);
            if (o * Predicates.incircle(x[a], y[a], x[b], y[b], x[vc], y[vc], x[vj], y[vj]) > 0) {
                c = j;
            }
        }
        fill(chain, lo, c);
        fill(chain, c, hi);
        int vc = chain.get(c);
        if (orient(a, b, vc) > 0) {
            fresh.add(a);
            fresh.add(b);
            fresh.add(vc);
        } else {
            fresh.add(b);
            fresh.add(a);
            fresh.add(vc);
        }
    }

    /** The triangles inside the polygon: reached from its edges' inner sides without crossing one. */
    private int[] interior(int convexSign) {
        int triangles = tri.length / 3;
        boolean[] in = new boolean[triangles];
        // The recovery is done with its stamps: their array holds the walk's stack (each
        // triangle is pushed once, when it is marked).
        int[] work = removedStamp;
        int top = 0, count = 0;
        for (int c = 0; c < tri.length; c++) {
            int u = tri[c], v = tri[TriangleAdjacency.next(c)];
            // With the polygon counter-clockwise its inside is left of each edge i -> i + 1.
            boolean innerSide = u < m && v < m && (convexSign > 0 ? v == after(u) : u == after(v));
            if (innerSide && !in[c / 3]) {
                in[c / 3] = true;
                work[top++] = c / 3;
                count++;
            }
        }
        while (top > 0) {
            int t = work[--top];
            for (int i = 0; i < 3; i++) {
                int u = tri[3 * t + i], v = tri[3 * t + (i + 1) % 3];
                int o = nbr[3 * t + i];
                if (o >= 0 && !in[o] && !isPolygonEdge(u, v)) {
                    in[o] = true;
                    work[top++] = o;
                    count++;
                }
            }
        }
        int[] out = new int[3 * count];
        int k = 0;
        for (int t = 0; t < triangles; t++) {
            if (in[t]) {
                out[k++] = tri[3 * t];
                out[k++] = tri[3 * t + 1];
                out[k++] = tri[3 * t + 2];
            }
        }
        return out;
    }

    private boolean isPolygonEdge(int u, int v) {
        return u < m && v < m && (v == after(u) || u == after(v));
    }

    /** The polygon point after polygon point u (a branch, not a division: this runs for every corner). */
    private int after(int u) {
        return u + 1 == m ? 0 : u + 1;
    }

    private int cornerOf(int t, int v) {
        for (int i = 0; i < 3; i++) {
            if (tri[3 * t + i] == v) {
                return i;
            }
        }
        throw new IllegalStateException("point " + v + " is not a corner of triangle " + t);
    }

    /** The corner index i of t whose edge runs u -> v. */
    private int edgeCorner(int t, int u, int v) {
        for (int i = 0; i < 3; i++) {
            if (tri[3 * t + i] == u && tri[3 * t + (i + 1) % 3] == v) {
                return i;
            }
        }
        throw new IllegalStateException("triangle " + t + " has no edge " + u + "-" + v);
    }

    private int apex(int t, int p, int q) {
        for (int i = 0; i < 3; i++) {
            int v = tri[3 * t + i];
            if (v != p && v != q) {
                return v;
            }
        }
        throw new IllegalStateException("triangle " + t + " is degenerate");
    }

    private int orient(int a, int b, int c) {
        return Predicates.orient2d(x[a], y[a], x[b], y[b], x[c], y[c]);
    }
}
