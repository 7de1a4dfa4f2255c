package org.teddyx.geometry.triangulation;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.geometry.predicates.Predicates;

/**
 * Thesis Section II, the convex split: find a point p[k] whose determinant opposes the majority
 * (a concave point), walk on from p[k+1] to the first p[n] whose determinant about
 * (p[k-1], p[k], p[n]) has the majority sign, add the diagonal p[k]-p[n] as a constraint and
 * split the polygon there; repeat on both parts until every part is convex.
 *
 * <p>What is added to the thesis: the sign test alone only says that p[n] lies on the inner side
 * of the line through p[k-1] and p[k]; the segment p[k]-p[n] may still leave the polygon or
 * cross its edges. A candidate is therefore also required to be a true diagonal of the part
 * being split ({@link #isDiagonal}): strictly inside the angle at both of its ends and touching no
 * polygon edge or earlier diagonal anywhere else. Such a vertex
 * always exists when the walk goes far enough; if no candidate of the thesis's rule passes, the
 * first vertex that is a true diagonal is taken. Points between collinear edges (determinant 0)
 * are not split at: a straight angle is already convex.
 *
 * <p>Parts are rings of nodes in a doubly linked list, so a split is O(1); only the nodes whose
 * neighbours changed are looked at again, and a candidate is checked against the edges near it
 * through a {@link SegmentGrid}, so a blob-like stroke splits in about linear time.
 */
public final class ConvexSplit {
    private final double[] x;
    private final double[] y;
    private final int sign;
    private int[] vertex;
    private int[] next;
    private int[] prev;
    private int nodes;
    private final SegmentGrid edges;
    private final IntList diagonals = new IntList(16);

    private ConvexSplit(double[] x, double[] y, int sign) {
        this.x = x;
        this.y = y;
        this.sign = sign;
        int n = x.length;
        int capacity = 3 * n + 4;
        vertex = new int[capacity];
        next = new int[capacity];
        prev = new int[capacity];
        for (int i = 0; i < n; i++) {
            vertex[i] = i;
            next[i] = (i + 1) % n;
            prev[i] = (i + n - 1) % n;
        }
        nodes = n;
        edges = new SegmentGrid(x, y);
        for (int i = 0; i < n; i++) {
            edges.add(i, (i + 1) % n);
        }
    }

    /** The convex parts and the diagonals that separate them. */
    public record Result(List<int[]> pieces, List<int[]> diagonals) { }

    /**
     * Splits a simple polygon into convex parts.
     *
     * @param x, y the polygon's vertices in order
     * @param convexSign the sign of {@link Predicates#orient2d} at a convex vertex: +1 when the
     *        polygon runs counter-clockwise in x-right, y-up terms, -1 otherwise
     * @return the parts, each a ring of vertex indices in the polygon's own direction
     */
    public static Result split(double[] x, double[] y, int convexSign) {
        return new ConvexSplit(x, y, convexSign).run();
    }

    private Result run() {
        int n = x.length;
        IntList work = new IntList(2 * n);
        boolean[] queued = new boolean[3 * n + 4];
        for (int i = n - 1; i >= 0; i--) {
            work.add(i);
            queued[i] = true;
        }
        while (work.size() > 0) {
            int k = work.pop();
            queued[k] = false;
            if (!isConcave(k)) {
                continue;
            }
            int d = findDiagonal(k);
            int[] changed = split(k, d);
            for (int c : changed) {
                if (!queued[c]) {
                    queued[c] = true;
                    work.add(c);
                }
            }
        }
        return new Result(rings(), diagonalList());
    }

    private boolean isConcave(int k) {
        return orient(vertex[prev[k]], vertex[k], vertex[next[k]]) == -sign;
    }

    /** The node p[n] the thesis's walk stops at for the concave node k. */
    private int findDiagonal(int k) {
        int a = vertex[prev[k]], b = vertex[k];
        int stop = prev[k];
        for (int m = next[next[k]]; m != stop; m = next[m]) {
            if (orient(a, b, vertex[m]) == sign && isDiagonal(k, m)) {
                return m;
            }
        }
        for (int m = next[next[k]]; m != stop; m = next[m]) {
            if (isDiagonal(k, m)) {
                return m;
            }
        }
        throw new IllegalStateException("no diagonal from concave point " + b + " (" + x[b] + ", " + y[b]
                + "): the polygon is not simple");
    }

    /**
     * True when k-m is a diagonal of their ring: strictly inside the angle of the ring at k and
     * at m, and touching no polygon edge and no earlier diagonal except at k and m. Leaving the
     * ring would mean meeting its boundary, which is made of exactly those segments.
     */
    private boolean isDiagonal(int k, int m) {
        int vk = vertex[k], vm = vertex[m];
        return inCone(k, vm) && inCone(m, vk) && !edges.blocks(vk, vm);
    }

    /** True when vertex p lies strictly inside the angle of the ring at node k. */
    private boolean inCone(int k, int p) {
        int a = vertex[prev[k]], b = vertex[k], c = vertex[next[k]];
        if (orient(a, b, c) == sign) {
            return orient(a, b, p) == sign && orient(b, c, p) == sign;
        }
        return !(orient(a, b, p) != sign && orient(b, c, p) != sign);
    }

    /** Splits the ring of k and m along k-m; returns the nodes whose neighbours changed. */
    private int[] split(int k, int m) {
        ensureCapacity(nodes + 2);
        int k2 = nodes++, m2 = nodes++;
        vertex[k2] = vertex[k];
        vertex[m2] = vertex[m];
        int kp = prev[k], mn = next[m];
        // Piece A: k -> ... -> m -> k.
        next[m] = k;
        prev[k] = m;
        // Piece B: ... -> kp -> k2 -> m2 -> mn -> ...
        next[kp] = k2;
        prev[k2] = kp;
        next[k2] = m2;
        prev[m2] = k2;
        next[m2] = mn;
        prev[mn] = m2;
        diagonals.add(vertex[k]);
        diagonals.add(vertex[m]);
        edges.add(vertex[k], vertex[m]);
        return new int[] {m, k, m2, k2};
    }

    private void ensureCapacity(int size) {
        if (size > vertex.length) {
            int cap = Math.max(size, vertex.length * 2);
            vertex = Arrays.copyOf(vertex, cap);
            next = Arrays.copyOf(next, cap);
            prev = Arrays.copyOf(prev, cap);
        }
    }

    private List<int[]> rings() {
        boolean[] seen = new boolean[nodes];
        List<int[]> out = new ArrayList<>();
        IntList ring = new IntList(16);
        for (int s = 0; s < nodes; s++) {
            if (seen[s]) {
                continue;
            }
            ring.clear();
            int u = s;
            do {
                seen[u] = true;
                ring.add(vertex[u]);
                u = next[u];
            } while (u != s);
            out.add(ring.toArray());
        }
        return out;
    }

    private List<int[]> diagonalList() {
        List<int[]> out = new ArrayList<>(diagonals.size() / 2);
        for (int i = 0; i < diagonals.size(); i += 2) {
            out.add(new int[] {diagonals.get(i), diagonals.get(i + 1)});
        }
        return out;
    }

    private int orient(int a, int b, int c) {
        return Predicates.orient2d(x[a], y[a], x[b], y[b], x[c], y[c]);
    }
}
