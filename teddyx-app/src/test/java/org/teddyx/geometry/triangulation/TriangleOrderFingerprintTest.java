package org.teddyx.geometry.triangulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The triangulations list the same triangles in the same order as the code the fingerprints
 * below were taken from (before the stages stopped allocating per triangle). JTS and the
 * locally-Delaunay checks ({@link CdtOracleTest}) say which triangles are right; only a stored
 * fingerprint can say the order did not move, and the order decides the figures built on them
 * (the beautified inflation walks the triangles in list order).
 */
class TriangleOrderFingerprintTest {
    // Taken from the code before the change, one per polygon of polygons().
    private static final long[] EXACT = {0xf35d14f514af0fc1L, 0xacc4896b5e5efa39L, 0x8315c2679b31f307L,
        0x79636b070d36cd9dL, 0x3db5b550fc3cbfc4L, 0xdd50bad470925654L, 0xd14579def9677ba3L};
    private static final long[] THESIS_AND_FLIPPED = {0x507195b98c0fa74eL, 0x338c931c7832b7d5L, 0x62b84cf3663e60e0L,
        0x31a1d51396998860L, 0xaf9d36820941a495L, 0x7d1ae80717679e12L, 0xa036f2eb7105dd81L};
    private static final long WITH_INNER_POINTS = 0x643e121b13138402L;

    /** Blobs, near-circles (nearly every four points cocircular) and spiky stars, small to large. */
    private static List<Stroke> polygons() {
        Random rnd = new Random(77);
        List<Stroke> out = new ArrayList<>();
        out.add(TestPolygons.blob(rnd, 300, 0.5));
        out.add(TestPolygons.blob(rnd, 20_000, 0.2));
        out.add(TestPolygons.nearCircle(rnd, 500));
        out.add(TestPolygons.nearCircle(rnd, 20_000));
        out.add(TestPolygons.star(rnd, 60, 0.1, 500));
        out.add(TestPolygons.star(rnd, 400, 0.3, 100));
        out.add(TestPolygons.star(rnd, 2000, 0.05, 1000));
        return out.stream().map(StrokeValidator::validate).toList();
    }

    @Test
    void theExactCdtListsTheSameTrianglesInTheSameOrderAsBefore() {
        List<Stroke> polygons = polygons();
        long[] got = new long[polygons.size()];
        for (int k = 0; k < got.length; k++) {
            Stroke s = polygons.get(k);
            Triangulation t = Triangulator.triangulateValid(s, TriangulationMethod.EXACT);
            assertEquals(s.points(), t.points());
            got[k] = fingerprint(t);
        }
        assertEquals(hex(EXACT), hex(got));
    }

    @Test
    void theThesisRouteAndItsFlipsListTheSameTrianglesInTheSameOrderAsBefore() {
        List<Stroke> polygons = polygons();
        long[] got = new long[polygons.size()];
        for (int k = 0; k < got.length; k++) {
            Triangulator.Stages stages = Triangulator.stages(polygons.get(k));
            got[k] = 31 * fingerprint(stages.approximate()) + fingerprint(stages.flipped());
            assertEquals(fingerprint(stages.approximate()),
                    fingerprint(Triangulator.triangulateValid(polygons.get(k), TriangulationMethod.THESIS)));
        }
        assertEquals(hex(THESIS_AND_FLIPPED), hex(got));
    }

    @Test
    void theCdtWithInnerPointsListsTheSameTrianglesInTheSameOrderAsBefore() {
        Random rnd = new Random(5);
        Stroke polygon = StrokeValidator.validate(TestPolygons.nearCircle(rnd, 400));
        double[] ix = new double[300], iy = new double[300];
        double cx = 0, cy = 0;
        for (Point2 p : polygon.points()) {
            cx += p.x() / polygon.size();
            cy += p.y() / polygon.size();
        }
        double r = Math.hypot(polygon.x(0) - cx, polygon.y(0) - cy);
        for (int i = 0; i < ix.length; i++) {
            // Inside half the radius: well inside the near-circle.
            double a = 2 * Math.PI * rnd.nextDouble(), d = 0.5 * r * Math.sqrt(rnd.nextDouble());
            ix[i] = cx + d * Math.cos(a);
            iy[i] = cy + d * Math.sin(a);
        }
        assertEquals(Long.toHexString(WITH_INNER_POINTS),
                Long.toHexString(fingerprint(Triangulator.triangulateWithInnerPoints(polygon, ix, iy))));
    }

    /** An order-sensitive 64-bit hash (FNV-1a) of the point count and every triangle's corners in turn. */
    private static long fingerprint(Triangulation t) {
        long h = 0xcbf29ce484222325L;
        h = (h ^ t.points().size()) * 0x100000001b3L;
        for (Triangle tri : t.triangles()) {
            for (int i = 0; i < 3; i++) {
                h = (h ^ tri.corner(i)) * 0x100000001b3L;
            }
        }
        return h;
    }

    private static List<String> hex(long[] values) {
        List<String> out = new ArrayList<>();
        for (long v : values) {
            out.add(Long.toHexString(v));
        }
        return out;
    }
}
