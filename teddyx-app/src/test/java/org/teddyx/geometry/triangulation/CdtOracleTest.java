package org.teddyx.geometry.triangulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;
import org.teddyx.geometry.Invariants;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The exact CDT equals JTS's ConstrainedDelaunayTriangulator triangle for triangle, and equals
 * what Lawson's flips make of the thesis's approximate CDT; both methods cover the polygon.
 */
class CdtOracleTest {
    private static List<Stroke> randomPolygons() {
        Random rnd = new Random(51);
        List<Stroke> out = new ArrayList<>();
        for (int k = 0; k < 400; k++) {
            Stroke s = k % 2 == 0
                    ? TestPolygons.star(rnd, 3 + rnd.nextInt(80), 0.05 + 0.9 * rnd.nextDouble(), 10 + 1000 * rnd.nextDouble())
                    : TestPolygons.blob(rnd, 10 + rnd.nextInt(400), 4 * rnd.nextDouble());
            if (StrokeValidator.isValid(s)) {
                out.add(s);
            }
        }
        return out;
    }

    @Test
    void exactModeEqualsJtsOnRandomSimplePolygonsInGeneralPosition() {
        List<Stroke> polygons = randomPolygons();
        assertTrue(polygons.size() > 350);
        for (Stroke s : polygons) {
            Triangulation exact = Triangulator.triangulate(s, TriangulationMethod.EXACT);
            assertEquals(JtsOracle.jtsTriangles(s), JtsOracle.ourTriangles(exact), () -> "polygon " + s.points());
        }
    }

    @Test
    void lawsonFlipsOfTheThesisApproximationGiveTheExactCdt() {
        for (Stroke s : randomPolygons()) {
            Triangulator.Stages stages = Triangulator.stages(StrokeValidator.validate(s));
            assertEquals(JtsOracle.ourTriangles(Triangulator.triangulate(s, TriangulationMethod.EXACT)),
                    JtsOracle.ourTriangles(stages.flipped()), () -> "polygon " + s.points());
        }
    }

    @Test
    void bothMethodsCoverThePolygonExactlyAndExactIsLocallyDelaunay() {
        for (Stroke s : randomPolygons()) {
            for (TriangulationMethod m : TriangulationMethod.values()) {
                Triangulation t = Triangulator.triangulate(s, m);
                assertNull(Invariants.coversPolygonExactly(t.points(), s.size(), t.triangles()), m + " " + s.points());
                assertEquals(s.size() - 2, t.triangles().size());
            }
            Triangulation exact = Triangulator.triangulate(s, TriangulationMethod.EXACT);
            assertNull(Invariants.locallyDelaunay(exact.points(), exact.triangles()));
        }
    }

    @Test
    void theConvexSplitGivesConvexPiecesWhoseDiagonalsLieInside() {
        for (Stroke s : randomPolygons()) {
            Triangulator.Stages st = Triangulator.stages(StrokeValidator.validate(s));
            int sign = org.teddyx.geometry.stroke.StrokeOrientation.of(s).determinantSign();
            int vertices = 0;
            for (int[] piece : st.convexPieces()) {
                vertices += piece.length;
                for (int i = 0; i < piece.length; i++) {
                    int a = piece[(i + piece.length - 1) % piece.length], b = piece[i], c = piece[(i + 1) % piece.length];
                    assertTrue(org.teddyx.geometry.predicates.Predicates.orient2d(s.x(a), s.y(a), s.x(b), s.y(b),
                            s.x(c), s.y(c)) != -sign, "concave point in a piece");
                }
            }
            // k diagonals make k + 1 pieces, each diagonal counted in two of them.
            assertEquals(st.diagonals().size() + 1, st.convexPieces().size());
            assertEquals(s.size() + 2 * st.diagonals().size(), vertices);
            for (int[] d : st.diagonals()) {
                for (int e = 0; e < s.size(); e++) {
                    int f = (e + 1) % s.size();
                    if (e == d[0] || e == d[1] || f == d[0] || f == d[1]) {
                        continue;
                    }
                    assertTrue(!org.teddyx.geometry.predicates.Segments.intersect(s.x(d[0]), s.y(d[0]), s.x(d[1]), s.y(d[1]),
                            s.x(e), s.y(e), s.x(f), s.y(f)), "diagonal crosses edge " + e);
                }
            }
        }
    }

    /**
     * The corpus's simple polygons without holes. Where JTS and we differ, four points of a
     * quadrilateral are cocircular (the CDT is not unique): then both must be locally Delaunay.
     */
    @Test
    void exactModeMatchesJtsOnTheCorpusPolygons() throws Exception {
        int compared = 0;
        for (Path file : TestPolygons.corpusPolygons()) {
            Stroke s;
            try {
                s = StrokeValidator.validate(StrokeFiles.read(file));
            } catch (InvalidStrokeException e) {
                continue;  // holes, Steiner points, or not simple: not a stroke
            }
            compared++;
            Triangulation exact = Triangulator.triangulate(s, TriangulationMethod.EXACT);
            assertNull(Invariants.coversPolygonExactly(exact.points(), s.size(), exact.triangles()), file.toString());
            assertNull(Invariants.locallyDelaunay(exact.points(), exact.triangles()), file.toString());
            Triangulation flipped = Triangulator.stages(s).flipped();
            assertNull(Invariants.locallyDelaunay(flipped.points(), flipped.triangles()), file.toString());
            if (Invariants.hasCocircularQuadrilateral(exact.points(), exact.triangles())) {
                // The CDT is not unique: every answer must still be one.
                assertNull(Invariants.locallyDelaunay(exact.points(), jtsTriangulation(s, exact.points())), file + " (JTS)");
                continue;
            }
            assertEquals(JtsOracle.jtsTriangles(s), JtsOracle.ourTriangles(exact), file.toString());
            assertEquals(JtsOracle.ourTriangles(exact), JtsOracle.ourTriangles(flipped), file.toString());
        }
        assertTrue(compared >= 15, compared + " corpus polygons compared");
    }

    private static List<Triangle> jtsTriangulation(Stroke s, List<Point2> points) {
        java.util.Map<Point2, Integer> index = new java.util.HashMap<>();
        for (int i = 0; i < points.size(); i++) {
            index.put(points.get(i), i);
        }
        Geometry tris = ConstrainedDelaunayTriangulator.triangulate(JtsOracle.polygon(s));
        List<Triangle> out = new ArrayList<>();
        for (int i = 0; i < tris.getNumGeometries(); i++) {
            Coordinate[] c = tris.getGeometryN(i).getCoordinates();
            int a = index.get(new Point2(c[0].x, c[0].y)), b = index.get(new Point2(c[1].x, c[1].y)),
                    d = index.get(new Point2(c[2].x, c[2].y));
            boolean ccw = org.teddyx.geometry.predicates.Predicates.orient2d(c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y) > 0;
            out.add(ccw ? new Triangle(a, b, d) : new Triangle(a, d, b));
        }
        return out;
    }
}
