package org.teddyx.geometry.triangulation;

import java.util.AbstractList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.RandomAccess;
import org.teddyx.geometry.Point2;

/**
 * A triangulation of a stroke's polygon: the stroke's points, in stroke order, and triangles over
 * them, each counter-clockwise in x-right, y-up terms (positive
 * {@link org.teddyx.geometry.predicates.Predicates#orient2d}; clockwise on the y-down sketchpad).
 * The triangles cover the polygon exactly and every polygon edge is a triangle edge.
 *
 * <p>Immutable. It keeps flat coordinate and corner arrays, not an object per point and per
 * triangle (two thirds of the exact CDT's memory at 100k points went to those objects);
 * {@link #points()} and {@link #triangles()} are read-only views over the arrays.
 */
public final class Triangulation {
    private final double[] x;
    private final double[] y;
    private final int[] corners;

    private Triangulation(double[] x, double[] y, int[] corners) {
        this.x = x;
        this.y = y;
        this.corners = corners;
    }

    public Triangulation(List<Point2> points, List<Triangle> triangles) {
        this(new double[points.size()], new double[points.size()], new int[3 * triangles.size()]);
        for (int i = 0; i < x.length; i++) {
            Point2 p = points.get(i);
            x[i] = p.x();
            y[i] = p.y();
        }
        for (int t = 0; t < triangles.size(); t++) {
            Triangle tri = triangles.get(t);
            corners[3 * t] = tri.a();
            corners[3 * t + 1] = tri.b();
            corners[3 * t + 2] = tri.c();
        }
    }

    /** Builds one from flat arrays (three point indices per triangle), copied. */
    public static Triangulation of(double[] x, double[] y, int[] flatTriangles) {
        if (x.length != y.length || flatTriangles.length % 3 != 0) {
            throw new IllegalArgumentException(x.length + " x, " + y.length + " y coordinates and "
                    + flatTriangles.length + " corners: need as many x as y and three corners per triangle");
        }
        return new Triangulation(x.clone(), y.clone(), flatTriangles.clone());
    }

    /** The same without the copies, for arrays made for it that nobody writes to afterwards. */
    static Triangulation adopt(double[] x, double[] y, int[] flatTriangles) {
        return new Triangulation(x, y, flatTriangles);
    }

    /** The points, in stroke order (a read-only view). */
    public List<Point2> points() {
        return new Points();
    }

    /** The triangles (a read-only view). */
    public List<Triangle> triangles() {
        return new Triangles();
    }

    /** The triangles as a flat array, three point indices each (a copy). */
    public int[] flatTriangles() {
        return corners.clone();
    }

    /** A copy of the x coordinates. */
    public double[] xs() {
        return x.clone();
    }

    /** A copy of the y coordinates. */
    public double[] ys() {
        return y.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Triangulation t && Arrays.equals(x, t.x) && Arrays.equals(y, t.y) && Arrays.equals(corners, t.corners);
    }

    @Override
    public int hashCode() {
        return Objects.hash(Arrays.hashCode(x), Arrays.hashCode(y), Arrays.hashCode(corners));
    }

    @Override
    public String toString() {
        return "Triangulation[points=" + points() + ", triangles=" + triangles() + "]";
    }

    private final class Points extends AbstractList<Point2> implements RandomAccess {
        @Override
        public Point2 get(int i) {
            Objects.checkIndex(i, x.length);
            return new Point2(x[i], y[i]);
        }

        @Override
        public int size() {
            return x.length;
        }
    }

    private final class Triangles extends AbstractList<Triangle> implements RandomAccess {
        @Override
        public Triangle get(int t) {
            Objects.checkIndex(t, corners.length / 3);
            return new Triangle(corners[3 * t], corners[3 * t + 1], corners[3 * t + 2]);
        }

        @Override
        public int size() {
            return corners.length / 3;
        }
    }
}
