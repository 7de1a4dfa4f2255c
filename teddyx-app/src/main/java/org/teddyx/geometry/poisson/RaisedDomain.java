package org.teddyx.geometry.poisson;

import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.mesh.TriangleMesh;

/**
 * A height field over an even triangulation of a stroke's inside, made a closed figure: each
 * inner point raised to its height and mirrored below, the stroke's points (the first ones of the
 * triangulation, at height 0) shared by both halves. The inflations that raise such a domain
 * (Poisson's, the disc inflation) differ only in the heights.
 */
public final class RaisedDomain {
    private RaisedDomain() {}

    /**
     * The closed figure of {@code t} with point {@code i} at {@code heights[i]} above and below
     * the plane (the first {@code boundary} points, on the stroke, at 0), in the triangulation's
     * own frame.
     */
    public static TriangleMesh mirrored(Triangulation t, int boundary, double[] heights) {
        int m = boundary, n = t.points().size(), inner = n - m;
        if (heights.length != n) {
            throw new IllegalArgumentException(heights.length + " heights for " + n + " points");
        }
        // Vertices: the stroke's points, the inner points above, the inner points below.
        double[] xyz = new double[3 * (m + 2 * inner)];
        List<Point2> pts = t.points();
        for (int i = 0; i < n; i++) {
            double h = i < m ? 0 : heights[i];
            put(xyz, i, pts.get(i), h);
            if (i >= m) {
                put(xyz, i + inner, pts.get(i), -h);
            }
        }
        List<Triangle> tris = t.triangles();
        int[] out = new int[6 * tris.size()];
        int k = 0;
        // The CDT's triangles are counter-clockwise: the upper half faces +z as they are, the
        // lower half, turned, faces -z.
        for (Triangle tri : tris) {
            out[k++] = tri.a();
            out[k++] = tri.b();
            out[k++] = tri.c();
        }
        for (Triangle tri : tris) {
            out[k++] = below(tri.a(), m, inner);
            out[k++] = below(tri.c(), m, inner);
            out[k++] = below(tri.b(), m, inner);
        }
        return new TriangleMesh(xyz, out);
    }

    private static int below(int v, int m, int inner) {
        return v < m ? v : v + inner;
    }

    private static void put(double[] xyz, int v, Point2 p, double z) {
        xyz[3 * v] = p.x();
        xyz[3 * v + 1] = p.y();
        xyz[3 * v + 2] = z;
    }
}
