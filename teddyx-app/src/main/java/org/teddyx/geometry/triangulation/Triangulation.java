package org.teddyx.geometry.triangulation;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.Point2;

/**
 * A triangulation of a stroke's polygon: the stroke's points, in stroke order, and triangles over
 * them, each counter-clockwise in x-right, y-up terms (positive
 * {@link org.teddyx.geometry.predicates.Predicates#orient2d}; clockwise on the y-down sketchpad).
 * The triangles cover the polygon exactly and every polygon edge is a triangle edge.
 */
public record Triangulation(List<Point2> points, List<Triangle> triangles) {
    public Triangulation {
        points = List.copyOf(points);
        triangles = List.copyOf(triangles);
    }

    /** Builds one from flat arrays (three point indices per triangle). */
    public static Triangulation of(double[] x, double[] y, int[] flatTriangles) {
        List<Point2> pts = new ArrayList<>(x.length);
        for (int i = 0; i < x.length; i++) {
            pts.add(new Point2(x[i], y[i]));
        }
        List<Triangle> tris = new ArrayList<>(flatTriangles.length / 3);
        for (int t = 0; t < flatTriangles.length; t += 3) {
            tris.add(new Triangle(flatTriangles[t], flatTriangles[t + 1], flatTriangles[t + 2]));
        }
        return new Triangulation(pts, tris);
    }

    /** The triangles as a flat array, three point indices each. */
    public int[] flatTriangles() {
        int[] out = new int[3 * triangles.size()];
        for (int t = 0; t < triangles.size(); t++) {
            Triangle tri = triangles.get(t);
            out[3 * t] = tri.a();
            out[3 * t + 1] = tri.b();
            out[3 * t + 2] = tri.c();
        }
        return out;
    }

    public double[] xs() {
        double[] out = new double[points.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = points.get(i).x();
        }
        return out;
    }

    public double[] ys() {
        double[] out = new double[points.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = points.get(i).y();
        }
        return out;
    }
}
