package org.teddyx.geometry.triangulation;

/**
 * One step of the divide-and-conquer Delaunay triangulation of a convex piece, as the thesis
 * pictures them (Section II, Illustrations 5-14), recorded by the triangulator itself when asked
 * ({@link Triangulator#delaunayTrace}). Subsets are ranges {@code [lo, hi)} of the piece's points
 * sorted by x, then y ({@link DelaunayTrace#sorted()}); points are the stroke's vertex indices; and
 * {@code edges} is every edge of the triangulation at that moment, two vertex indices each.
 */
public sealed interface DelaunayStep {
    /** The edges present after (or, for a test, during) the step: vertex pairs, flat. */
    int[] edges();

    /** The points {@code [lo, hi)} are halved: {@code [lo, mid)} is the left subset, the odd point on the left. */
    record Divided(int lo, int mid, int hi, int[] edges) implements DelaunayStep { }

    /** A subset of two or three points joined by edges, the bottom of the recursion. */
    record Joined(int lo, int hi, int[] edges) implements DelaunayStep { }

    /**
     * The current base edge of the merge of {@code [lo, mid)} and {@code [mid, hi)}, from its left
     * point to its right point, with the candidates of each side in the order of their angle with
     * it (the points joined to the base point on that side making less than 180 degrees with the
     * base edge). The first of a merge is the lowest common tangent.
     */
    record BaseEdge(int lo, int mid, int hi, int left, int right, int[] leftCandidates, int[] rightCandidates, int[] edges)
            implements DelaunayStep { }

    /**
     * The circumcircle test of one side: does the circle through the base edge's points and the
     * {@code candidate} contain the {@code next} candidate? If so the edge from the base point to
     * the candidate is not Delaunay and goes.
     */
    record CircumcircleTest(int left, int right, boolean leftSide, int candidate, int next, boolean contains, int[] edges)
            implements DelaunayStep { }

    /** A candidate's edge deleted from the triangulation after its circumcircle test failed. */
    record EdgeDeleted(int from, int to, boolean leftSide, int[] edges) implements DelaunayStep { }

    /**
     * The choice of the next base point between the two sides' candidates (-1 when a side has
     * none): the left one is taken when the circle through the base edge and the right candidate
     * contains it, or when the right side has none. {@code edges} includes the new base edge.
     */
    record NewBase(int left, int right, int leftCandidate, int rightCandidate, boolean tookLeft, int[] edges)
            implements DelaunayStep { }

    /** The subsets {@code [lo, mid)} and {@code [mid, hi)} merged: neither side has a candidate left. */
    record Merged(int lo, int mid, int hi, int[] edges) implements DelaunayStep { }
}
