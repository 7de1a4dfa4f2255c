package org.teddyx.geometry.triangulation;

import java.util.List;

/**
 * The divide-and-conquer Delaunay triangulation of one convex piece, step by step: the piece's
 * points in the order the algorithm sorts them, every step it took, and the triangles it made
 * (three vertex indices each, counter-clockwise). For the thesis's Illustrations 5-14.
 */
public record DelaunayTrace(int[] sorted, List<DelaunayStep> steps, int[] triangles) {
    public DelaunayTrace {
        sorted = sorted.clone();
        steps = List.copyOf(steps);
        triangles = triangles.clone();
    }

    @Override
    public int[] sorted() {
        return sorted.clone();
    }

    @Override
    public int[] triangles() {
        return triangles.clone();
    }
}
