package org.teddyx.cli;

import java.io.IOException;
import java.util.List;
import java.util.Locale;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.geometry.triangulation.Triangle;

/**
 * Writes a 2D triangulation as Wavefront OBJ in the plane z = 0: comment lines, then
 * {@code v x y 0} per point and {@code f i j k} per triangle (1-based), counter-clockwise in
 * x-right, y-up terms so the faces' normals point to +z. Written atomically.
 */
final class PlanarObjWriter {
    private PlanarObjWriter() {}

    static void write(java.nio.file.Path target, List<String> comments, List<Point2> points, List<Triangle> triangles)
            throws IOException {
        StringBuilder out = new StringBuilder(32 * (points.size() + triangles.size()));
        for (String c : comments) {
            out.append("# ").append(c).append('\n');
        }
        for (Point2 p : points) {
            out.append("v ").append(number(p.x())).append(' ').append(number(p.y())).append(" 0\n");
        }
        for (Triangle t : triangles) {
            out.append("f ").append(t.a() + 1).append(' ').append(t.b() + 1).append(' ').append(t.c() + 1).append('\n');
        }
        StrokeFiles.writeAtomically(target, out.toString());
    }

    /** Shortest text that reads back as the same double (no exponent for ordinary sizes). */
    private static String number(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return String.format(Locale.ROOT, "%d", (long) v);
        }
        return Double.toString(v);
    }
}
