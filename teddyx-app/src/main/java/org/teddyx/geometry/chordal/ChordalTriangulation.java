package org.teddyx.geometry.chordal;

import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.triangulation.Triangle;

/**
 * The final triangulation of a stroke (thesis Section II, Illustration 18): what the 3D step
 * inflates. Chordal points are raised and lowered; arcs are drawn from each boundary point over
 * the chordal points it is joined to.
 *
 * <ul>
 *   <li>{@code points}: the first {@code boundaryCount} are the stroke's points, in stroke order
 *       (boundary points); the rest are chordal-axis points (edge midpoints, junction centroids,
 *       the centres of the terminal fans). {@link #isChordal} tells them apart.</li>
 *   <li>{@code triangles}: counter-clockwise in x-right, y-up terms (positive orient2d), covering
 *       the stroke's polygon exactly. Every triangle has one or two chordal corners and the rest
 *       boundary corners, and every stroke edge is a triangle edge.</li>
 *   <li>{@code axis}: the pruned chordal axis as a tree on the chordal points only (indices into
 *       {@code points}); each of its edges is also a triangle edge. {@code terminals} are its
 *       leaves (the centres of the terminal fans; a lone chordal point counts too),
 *       {@code junctions} the centroids of junction triangles. Split the axis into curves at the
 *       junctions (thesis: B-spline smoothing per branch).</li>
 * </ul>
 */
public record ChordalTriangulation(List<Point2> points, int boundaryCount, List<Triangle> triangles,
        List<AxisEdge> axis, List<Integer> terminals, List<Integer> junctions) {
    public ChordalTriangulation {
        points = List.copyOf(points);
        triangles = List.copyOf(triangles);
        axis = List.copyOf(axis);
        terminals = List.copyOf(terminals);
        junctions = List.copyOf(junctions);
        if (boundaryCount < 3 || boundaryCount > points.size()) {
            throw new IllegalArgumentException("boundary count " + boundaryCount + " of " + points.size() + " points");
        }
    }

    /** True when point i is a chordal-axis point, false when it is a stroke (boundary) point. */
    public boolean isChordal(int i) {
        return i >= boundaryCount;
    }

    /** The number of chordal-axis points. */
    public int chordalCount() {
        return points.size() - boundaryCount;
    }
}
