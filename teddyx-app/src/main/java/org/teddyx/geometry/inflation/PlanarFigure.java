package org.teddyx.geometry.inflation;

import java.util.Arrays;

/**
 * The flat figure the inflation lifts into 3D: the final triangulation of the stroke (thesis
 * Section II, Illustration 18), whose points are either boundary points (the stroke's own, which
 * stay in the drawing plane) or chordal points (on the pruned chordal axis, which are raised and
 * lowered), its counter-clockwise triangles (in a y-up frame), and the edges of the chordal axis.
 *
 * <p>Well-formed means what the mesh construction needs to give a closed surface: every triangle
 * is counter-clockwise and has a chordal corner; the triangles form a disk (each edge in one or
 * two triangles, each boundary point on exactly two boundary edges); the edges on the rim are
 * exactly the edges between two boundary points. The constructor checks all of it.
 */
public record PlanarFigure(double[] xy, boolean[] chordal, int[] triangles, int[] axisEdges) {
    /**
     * @param xy x, y of each point, flat
     * @param chordal per point: on the chordal axis (true) or on the stroke (false)
     * @param triangles three point indices per triangle, counter-clockwise, flat
     * @param axisEdges two chordal point indices per edge of the chordal axis, flat
     * @throws IllegalArgumentException naming the triangle, edge or point that is wrong
     */
    public PlanarFigure {
        xy = xy.clone();
        chordal = chordal.clone();
        triangles = triangles.clone();
        axisEdges = axisEdges.clone();
        PlanarFigureCheck.check(xy, chordal, triangles, axisEdges);
    }

    @Override
    public double[] xy() {
        return xy.clone();
    }

    @Override
    public boolean[] chordal() {
        return chordal.clone();
    }

    @Override
    public int[] triangles() {
        return triangles.clone();
    }

    @Override
    public int[] axisEdges() {
        return axisEdges.clone();
    }

    public int pointCount() {
        return chordal.length;
    }

    public int triangleCount() {
        return triangles.length / 3;
    }

    public int axisEdgeCount() {
        return axisEdges.length / 2;
    }

    public double x(int p) {
        return xy[2 * p];
    }

    public double y(int p) {
        return xy[2 * p + 1];
    }

    public boolean isChordal(int p) {
        return chordal[p];
    }

    /** Corner {@code c} (0, 1 or 2) of triangle {@code t}. */
    public int corner(int t, int c) {
        return triangles[3 * t + c];
    }

    /** End {@code end} (0 or 1) of axis edge {@code e}. */
    public int axisEnd(int e, int end) {
        return axisEdges[2 * e + end];
    }

    /** The same triangulation with the points moved to {@code newXy} (checked again). */
    public PlanarFigure withPoints(double[] newXy) {
        return new PlanarFigure(newXy, chordal, triangles, axisEdges);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PlanarFigure f && Arrays.equals(xy, f.xy) && Arrays.equals(chordal, f.chordal)
                && Arrays.equals(triangles, f.triangles) && Arrays.equals(axisEdges, f.axisEdges);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(xy) * 31 + Arrays.hashCode(triangles);
    }

    @Override
    public String toString() {
        return "PlanarFigure[" + pointCount() + " points, " + triangleCount() + " triangles, "
                + axisEdgeCount() + " axis edges]";
    }
}
