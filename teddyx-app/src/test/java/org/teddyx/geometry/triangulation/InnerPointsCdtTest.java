package org.teddyx.geometry.triangulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The exact CDT with points inside the polygon: every polygon edge is an edge, every point a
 * corner, the triangles tile the polygon (JTS measures its area), and every edge that is not the
 * polygon's is locally Delaunay (the exact incircle test), which characterises the CDT.
 */
class InnerPointsCdtTest {
    @Test
    void theTriangulationWithInnerPointsIsTheirConstrainedDelaunayTriangulationOfThePolygon() {
        Random rnd = new Random(23);
        GeometryFactory gf = new GeometryFactory();
        for (int k = 0; k < 60; k++) {
            Stroke polygon = StrokeValidator.validate(TestPolygons.blob(rnd, 20 + rnd.nextInt(200), 0.3));
            Polygon jts = jts(gf, polygon);
            List<double[]> inner = new ArrayList<>();
            double[] env = {jts.getEnvelopeInternal().getMinX(), jts.getEnvelopeInternal().getMaxX(),
                jts.getEnvelopeInternal().getMinY(), jts.getEnvelopeInternal().getMaxY()};
            while (inner.size() < 150) {
                double x = env[0] + rnd.nextDouble() * (env[1] - env[0]), y = env[2] + rnd.nextDouble() * (env[3] - env[2]);
                var p = gf.createPoint(new Coordinate(x, y));
                if (jts.contains(p) && jts.getExteriorRing().distance(p) > 1e-6 * (env[1] - env[0])) {
                    inner.add(new double[] {x, y});
                }
            }
            double[] ix = inner.stream().mapToDouble(p -> p[0]).toArray(), iy = inner.stream().mapToDouble(p -> p[1]).toArray();
            Triangulation t = Triangulator.triangulateWithInnerPoints(polygon, ix, iy);
            int m = polygon.size(), n = m + inner.size();
            assertEquals(n, t.points().size());

            Map<Long, Integer> opposite = new HashMap<>();
            boolean[] used = new boolean[n];
            double area = 0;
            for (Triangle tri : t.triangles()) {
                Point2 a = t.points().get(tri.a()), b = t.points().get(tri.b()), c = t.points().get(tri.c());
                assertTrue(Predicates.orient2d(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()) > 0, "counter-clockwise");
                area += ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x())) / 2;
                for (int i = 0; i < 3; i++) {
                    used[tri.corner(i)] = true;
                    opposite.put(key(tri.corner(i), tri.corner((i + 1) % 3)), tri.corner((i + 2) % 3));
                }
            }
            assertEquals(jts.getArea(), area, 1e-9 * jts.getArea(), "the triangles tile the polygon, set " + k);
            for (int v = 0; v < n; v++) {
                assertTrue(used[v], "point " + v + " is a corner");
            }
            for (int i = 0; i < m; i++) {
                int j = (i + 1) % m;
                assertTrue(opposite.containsKey(key(i, j)) || opposite.containsKey(key(j, i)), "polygon edge " + i + "-" + j);
            }
            for (Map.Entry<Long, Integer> e : opposite.entrySet()) {
                int u = (int) (e.getKey() >>> 32), v = (int) (long) e.getKey();
                Integer across = opposite.get(key(v, u));
                if (across == null) {
                    continue;  // a polygon edge
                }
                Point2 a = t.points().get(u), b = t.points().get(v), c = t.points().get(e.getValue()), d = t.points().get(across);
                assertTrue(Predicates.incircle(a.x(), a.y(), b.x(), b.y(), c.x(), c.y(), d.x(), d.y()) <= 0,
                        "edge " + u + "-" + v + " is locally Delaunay, set " + k);
            }
        }
    }

    private static Polygon jts(GeometryFactory gf, Stroke s) {
        Coordinate[] cs = new Coordinate[s.size() + 1];
        for (int i = 0; i < s.size(); i++) {
            cs[i] = new Coordinate(s.x(i), s.y(i));
        }
        cs[s.size()] = cs[0];
        return gf.createPolygon(cs);
    }

    private static long key(int u, int v) {
        return ((long) u << 32) | (v & 0xffffffffL);
    }
}
