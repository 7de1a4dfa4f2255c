package org.teddyx.geometry.triangulation;

import org.teddyx.geometry.predicates.Predicates;

/**
 * Lawson's flip algorithm (C. L. Lawson, "Software for C1 surface interpolation", 1977) turned
 * on a constrained triangulation: every edge shared by two triangles whose quadrilateral puts
 * the far vertex strictly inside the circumcircle of the near triangle is flipped to the other
 * diagonal, and the four edges around it are looked at again, until every such edge is locally
 * Delaunay. Boundary edges (one triangle) are the constraints and never move. Locally Delaunay
 * everywhere means the result is the constrained Delaunay triangulation (Chew 1989); it is
 * unique when no four vertices of a quadrilateral are cocircular.
 *
 * <p>An edge that fails the in-circle test always has a strictly convex quadrilateral, so every
 * flip is legal; every flip strictly improves the triangulation, so the loop ends.
 */
final class LawsonFlips {
    private final double[] x;
    private final double[] y;
    private final int[] tri;
    private final int[] nbr;
    private final IntList work;
    private int flips;

    private LawsonFlips(double[] x, double[] y, int[] tri, int[] nbr) {
        this.x = x;
        this.y = y;
        this.tri = tri;
        this.nbr = nbr;
        this.work = new IntList(tri.length);
    }

    /**
     * Flips the triangles in place (three counter-clockwise corners each; {@code nbr} as
     * {@link TriangleAdjacency#neighbors} gives it, kept up to date) until every interior edge is
     * locally Delaunay. Returns the number of flips.
     */
    static int run(double[] x, double[] y, int[] tri, int[] nbr) {
        LawsonFlips f = new LawsonFlips(x, y, tri, nbr);
        for (int c = 0; c < tri.length; c++) {
            if (nbr[c] > c / 3) {
                f.work.add(c);
            }
        }
        f.drain();
        return f.flips;
    }

    /** True when the edge at corner c (from corner c to the next) is locally Delaunay or on the boundary. */
    static boolean isLocallyDelaunay(double[] x, double[] y, int[] tri, int[] nbr, int c) {
        int u = nbr[c];
        if (u < 0) {
            return true;
        }
        int a = tri[c], b = tri[TriangleAdjacency.next(c)], apex = tri[TriangleAdjacency.next(TriangleAdjacency.next(c))];
        int d = opposite(tri, u, a, b);
        return Predicates.incircle(x[a], y[a], x[b], y[b], x[apex], y[apex], x[d], y[d]) <= 0;
    }

    private void drain() {
        while (work.size() > 0) {
            int c = work.pop();
            int u = nbr[c];
            if (u < 0) {
                continue;
            }
            int t = c / 3;
            int i = c - 3 * t;
            int a = tri[c], b = tri[3 * t + (i + 1) % 3], apex = tri[3 * t + (i + 2) % 3];
            int j = cornerOf(u, b);  // in u the edge runs b -> a, starting at corner j
            int d = tri[3 * u + (j + 2) % 3];
            if (Predicates.incircle(x[a], y[a], x[b], y[b], x[apex], y[apex], x[d], y[d]) > 0) {
                flip(t, i, u, j);
            }
        }
    }

    /**
     * Replaces t = (a, b, c) and u = (b, a, d) by t = (a, d, c) and u = (d, b, c), fixing the
     * neighbours and queueing the four outer edges.
     */
    private void flip(int t, int i, int u, int j) {
        int a = tri[3 * t + i], b = tri[3 * t + (i + 1) % 3], c = tri[3 * t + (i + 2) % 3];
        int d = tri[3 * u + (j + 2) % 3];
        int nBC = nbr[3 * t + (i + 1) % 3], nCA = nbr[3 * t + (i + 2) % 3];
        int nAD = nbr[3 * u + (j + 1) % 3], nDB = nbr[3 * u + (j + 2) % 3];
        set(t, a, d, c, nAD, u, nCA);
        set(u, d, b, c, nDB, nBC, t);
        repoint(nAD, u, t);
        repoint(nBC, t, u);
        flips++;
        work.add(3 * t);      // a-d
        work.add(3 * t + 2);  // c-a
        work.add(3 * u);      // d-b
        work.add(3 * u + 1);  // b-c
    }

    private void set(int t, int p, int q, int r, int nPQ, int nQR, int nRP) {
        tri[3 * t] = p;
        tri[3 * t + 1] = q;
        tri[3 * t + 2] = r;
        nbr[3 * t] = nPQ;
        nbr[3 * t + 1] = nQR;
        nbr[3 * t + 2] = nRP;
    }

    private void repoint(int s, int from, int to) {
        if (s < 0) {
            return;
        }
        for (int k = 0; k < 3; k++) {
            if (nbr[3 * s + k] == from) {
                nbr[3 * s + k] = to;
                return;
            }
        }
    }

    private int cornerOf(int t, int v) {
        for (int k = 0; k < 3; k++) {
            if (tri[3 * t + k] == v) {
                return k;
            }
        }
        throw new IllegalStateException("vertex " + v + " is not a corner of triangle " + t);
    }

    private static int opposite(int[] tri, int u, int a, int b) {
        for (int k = 0; k < 3; k++) {
            int v = tri[3 * u + k];
            if (v != a && v != b) {
                return v;
            }
        }
        throw new IllegalStateException("triangle " + u + " is degenerate");
    }
}
