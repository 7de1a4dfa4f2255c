package org.teddyx.geometry.smoothing;

import java.util.ArrayList;
import java.util.List;

/**
 * Splits the chordal axis into the curves the B-spline smoothing fits, separated at the junction
 * points (thesis Section II: "the chordal axis must be split into curves separated by the
 * junction points", where the axis changes direction too sharply for one curve). Terminal points
 * end curves as well. A point is a break point when its axis degree is not two, or when the
 * caller marks it (a junction whose branches were pruned down to two).
 */
public final class AxisCurves {
    private AxisCurves() {}

    /**
     * @param pointCount the number of points the indices refer to
     * @param axisEdges pairs of point indices, flat: the edges of the chordal axis
     * @param breakPoints extra points at which curves must be split (may be empty)
     * @return every curve, each edge of the axis in exactly one of them
     */
    public static List<AxisCurve> split(int pointCount, int[] axisEdges, int[] breakPoints) {
        if (axisEdges.length % 2 != 0) {
            throw new IllegalArgumentException("axis edges length " + axisEdges.length + " is odd");
        }
        int[] degree = new int[pointCount];
        for (int p : axisEdges) {
            degree[p]++;
        }
        // Compact adjacency: neighbours of p are adjacency[start[p] .. start[p + 1]).
        int[] start = new int[pointCount + 1];
        for (int p = 0; p < pointCount; p++) {
            start[p + 1] = start[p] + degree[p];
        }
        int[] adjacency = new int[axisEdges.length];
        int[] edgeOf = new int[axisEdges.length];
        int[] fill = start.clone();
        for (int e = 0; e < axisEdges.length / 2; e++) {
            int a = axisEdges[2 * e], b = axisEdges[2 * e + 1];
            if (a == b) {
                throw new IllegalArgumentException("axis edge " + e + " joins point " + a + " to itself");
            }
            adjacency[fill[a]] = b;
            edgeOf[fill[a]++] = e;
            adjacency[fill[b]] = a;
            edgeOf[fill[b]++] = e;
        }
        boolean[] isBreak = new boolean[pointCount];
        for (int p = 0; p < pointCount; p++) {
            isBreak[p] = degree[p] != 2;
        }
        for (int p : breakPoints) {
            isBreak[p] = true;
        }
        boolean[] used = new boolean[axisEdges.length / 2];
        List<AxisCurve> curves = new ArrayList<>();
        for (int p = 0; p < pointCount; p++) {
            if (!isBreak[p] || degree[p] == 0) {
                continue;
            }
            for (int k = start[p]; k < start[p + 1]; k++) {
                if (!used[edgeOf[k]]) {
                    curves.add(walk(p, k, adjacency, edgeOf, start, isBreak, used, false));
                }
            }
        }
        // What is left are loops of degree-two points with no break point on them.
        for (int p = 0; p < pointCount; p++) {
            if (degree[p] > 0 && !used[edgeOf[start[p]]]) {
                curves.add(walk(p, start[p], adjacency, edgeOf, start, isBreak, used, true));
            }
        }
        return curves;
    }

    private static AxisCurve walk(int from, int slot, int[] adjacency, int[] edgeOf, int[] start,
            boolean[] isBreak, boolean[] used, boolean loop) {
        List<Integer> path = new ArrayList<>();
        path.add(from);
        int current = from;
        while (true) {
            used[edgeOf[slot]] = true;
            int next = adjacency[slot];
            if (loop && next == from) {
                break;
            }
            path.add(next);
            if (isBreak[next]) {
                break;
            }
            current = next;
            slot = -1;
            for (int k = start[current]; k < start[current + 1]; k++) {
                if (!used[edgeOf[k]]) {
                    slot = k;
                    break;
                }
            }
            if (slot < 0) {
                break;
            }
        }
        return new AxisCurve(path.stream().mapToInt(Integer::intValue).toArray(), loop);
    }
}
