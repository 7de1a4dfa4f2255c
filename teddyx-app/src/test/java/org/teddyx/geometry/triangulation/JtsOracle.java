package org.teddyx.geometry.triangulation;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;

/** JTS's constrained Delaunay triangulation, as a set of triangles named by their corner coordinates. */
final class JtsOracle {
    private static final GeometryFactory FACTORY = new GeometryFactory();

    private JtsOracle() {}

    static Polygon polygon(Stroke s) {
        Coordinate[] ring = new Coordinate[s.size() + 1];
        for (int i = 0; i < s.size(); i++) {
            ring[i] = new Coordinate(s.x(i), s.y(i));
        }
        ring[s.size()] = ring[0].copy();
        return FACTORY.createPolygon(ring);
    }

    static Set<String> jtsTriangles(Stroke s) {
        Geometry tris = ConstrainedDelaunayTriangulator.triangulate(polygon(s));
        Set<String> out = new HashSet<>();
        for (int i = 0; i < tris.getNumGeometries(); i++) {
            Coordinate[] c = tris.getGeometryN(i).getCoordinates();
            out.add(key(c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y));
        }
        return out;
    }

    static Set<String> ourTriangles(Triangulation t) {
        Set<String> out = new HashSet<>();
        List<Point2> p = t.points();
        for (Triangle tri : t.triangles()) {
            Point2 a = p.get(tri.a()), b = p.get(tri.b()), c = p.get(tri.c());
            out.add(key(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()));
        }
        return out;
    }

    /** An orientation-free name for a triangle: its corners sorted. */
    static String key(double ax, double ay, double bx, double by, double cx, double cy) {
        String[] k = {ax + "," + ay, bx + "," + by, cx + "," + cy};
        java.util.Arrays.sort(k);
        return k[0] + ";" + k[1] + ";" + k[2];
    }
}
