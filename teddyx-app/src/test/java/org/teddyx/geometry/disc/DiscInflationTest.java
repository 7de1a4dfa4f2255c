package org.teddyx.geometry.disc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.poisson.PoissonInflation;
import org.teddyx.geometry.smoothing.AxisCurve;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;
import org.teddyx.testing.TestFigures;

/**
 * The disc inflation, Teddy's round figure from the stroke's medial radius: the radius against
 * the discs a circle, a strip and a square have by construction, a sphere from a circle and a
 * round tube from a strip, and the beautified figure of Teddy's mode smooth on random blobs; the
 * thesis's mode as smooth, as high as the thesis's arcs along the axis.
 */
class DiscInflationTest {
    private static final FigureOptions TEDDY = FigureOptions.DEFAULT.withInflation(InflationOptions.DEFAULT.withMode(ElevationMode.TEDDY));
    private static final FigureOptions THESIS = FigureOptions.DEFAULT.withInflation(InflationOptions.DEFAULT.withMode(ElevationMode.THESIS));

    private static Stroke polygon(double[][] corners, double spacing) {
        List<Point2> out = new ArrayList<>();
        for (int i = 0; i < corners.length; i++) {
            double[] a = corners[i], b = corners[(i + 1) % corners.length];
            int pieces = (int) Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / spacing);
            for (int k = 0; k < pieces; k++) {
                double t = k / (double) pieces;
                out.add(new Point2(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])));
            }
        }
        return Stroke.of(out);
    }

    @Test
    void theMedialRadiusIsTheCirclesRadius_aStripsHalfWidth_andShrinksIntoASquaresCorner() {
        MedialRadius circle = MedialRadius.of(FigureStrokes.circle(200, 50));
        for (int i = 0; i < 200; i++) {
            assertEquals(50, circle.radius(i), 0.05, "circle point " + i);
        }
        // A 400 x 40 strip: along the middle of its long sides the largest disc is the strip's width.
        Stroke strip = polygon(new double[][] {{0, 0}, {400, 0}, {400, 40}, {0, 40}}, 2);
        MedialRadius s = MedialRadius.of(strip);
        for (int i = 0; i < strip.size(); i++) {
            if (strip.x(i) > 40 && strip.x(i) < 360) {
                assertEquals(20, s.radius(i), 1e-6, "strip point " + i + " at " + strip.point(i));
            }
        }
        // A square's side: the disc touching a point at distance u from a corner is the one that also
        // touches the other side there, radius u, until it reaches the half side.
        Stroke square = polygon(new double[][] {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 1);
        MedialRadius q = MedialRadius.of(square);
        for (int i = 0; i < square.size(); i++) {
            double x = square.x(i), y = square.y(i);
            if (y == 0 && x > 2 && x < 98) {
                assertEquals(Math.min(50, Math.min(x, 100 - x)), q.radius(i), 1e-6, "square point at " + x);
            }
        }
    }

    @Test
    void aCircleInflatesToASphere_andAStripToARoundTube() {
        TriangleMesh ball = DiscInflation.inflate(FigureStrokes.circle(120, 100), 1, 5);
        MeshChecker.assertWellFormed(ball, "circle");
        assertTrue(TestFigures.radialError(ball, 100) < 0.005, "radial error " + TestFigures.radialError(ball, 100));
        // Away from its ends, a strip of half width 20 is a tube of radius 20 about its middle line.
        TriangleMesh tube = DiscInflation.inflate(polygon(new double[][] {{0, 0}, {400, 0}, {400, 40}, {0, 40}}, 2), 1, 2);
        MeshChecker.assertWellFormed(tube, "strip");
        int inMiddle = 0;
        for (int v = 0; v < tube.vertexCount(); v++) {
            if (tube.x(v) > 80 && tube.x(v) < 320) {
                double r = Math.hypot(tube.y(v) - 20, tube.z(v));
                assertEquals(20, r, 0.2, "vertex " + v + " at x " + tube.x(v));
                inMiddle++;
            }
        }
        assertTrue(inMiddle > 1000, inMiddle + " vertices in the middle");
    }

    @Test
    void theElevationScalesTheHeightsAlone() {
        Stroke circle = FigureStrokes.circle(120, 100);
        TriangleMesh one = DiscInflation.inflate(circle, 1, 5), two = DiscInflation.inflate(circle, 2.5, 5);
        assertEquals(one.vertexCount(), two.vertexCount());
        for (int v = 0; v < one.vertexCount(); v++) {
            assertEquals(one.x(v), two.x(v), 0);
            assertEquals(one.y(v), two.y(v), 0);
            assertEquals(2.5 * one.z(v), two.z(v), 1e-9 * 100);
        }
    }

    @Test
    void teddysModeOnTheDefaultRoute_givesASphereFromACircle_withinOnePercent() {
        PlanarFigure circle = TestPolygons.flatFigure(FigureStrokes.circle(120, 100));
        assertTrue(TeddyPipeline.fromMedialRadius(TEDDY));
        TriangleMesh m = TeddyPipeline.shape(circle, TEDDY).mesh();
        MeshChecker.assertWellFormed(m, "circle");
        assertTrue(TestFigures.radialError(m, 100) < 0.01, "radial error " + TestFigures.radialError(m, 100));
        // The thesis's route keeps the chordal arcs, several per cent off.
        TriangleMesh faithful = TeddyPipeline.shape(circle, TEDDY.faithful()).mesh();
        assertTrue(TestFigures.radialError(faithful, 100) > 0.03, "faithful radial error " + TestFigures.radialError(faithful, 100));
    }

    @Test
    void teddysModeOnTheDefaultRoute_isSmoothOnRandomBlobs_dihedralP99AtMost15Degrees() {
        // The chordal arcs' beautified figure reached a dihedral p99 of 12.0-18.5 degrees on such blobs.
        assertTwelveBlobsMeetTheFigureBounds(TEDDY);
    }

    @Test
    void theLoweredProfileIsTheBallAtRatioOne_levelAtItsRatioOfTheRadius_andRoundAtTheRim() {
        for (double d = 0; d <= 10; d += 0.5) {
            assertEquals(Math.sqrt(d * (20 - d)), DiscInflation.lowered(d, 10, 1), 1e-12, "ratio 1 at " + d);
        }
        for (double s : new double[] {0.3, 0.45, 0.6, 0.7, 0.9}) {
            assertEquals(10 * s, DiscInflation.lowered(10, 10, s), 1e-12, "the top at ratio " + s);
            // Level at the top: the height a hair below it is the top's to second order.
            assertEquals(10 * s, DiscInflation.lowered(10 - 1e-4, 10, s), 1e-6, "level top at ratio " + s);
            // Near the stroke h^2 = 2 c d, with c the radius of curvature: sqrt(s) r, not the quarter
            // ellipse's s^2 r (held lower below s = 0.51, where the profile would otherwise fall before the top).
            double h = DiscInflation.lowered(1e-6, 10, s), c = h * h / (2 * 1e-6);
            assertEquals(s > 0.51 ? 10 * Math.sqrt(s) : 10 * (s * s + s * s / 0.5625), c, 1e-3 * 10, "rim radius at ratio " + s);
            assertTrue(c > 10 * s * s, "rounder than the quarter ellipse at ratio " + s);
            double previous = 0;
            for (double d = 0.01; d <= 10; d += 0.01) {
                double now = DiscInflation.lowered(d, 10, s);
                assertTrue(now >= previous, "rises at " + d + " for ratio " + s);
                previous = now;
            }
        }
    }

    @Test
    void theThesissModeOnTheDefaultRoute_isSmoothOnRandomBlobs_dihedralP99AtMost15Degrees() {
        // The chordal arcs' beautified figure reached a dihedral p99 of 15.6-19.9 degrees on such blobs.
        assertTrue(TeddyPipeline.fromMedialRadius(THESIS));
        assertTwelveBlobsMeetTheFigureBounds(THESIS);
    }

    @Test
    void aStarsTipsAreRoundedAndMeshedFinely_itsFigureFoldsNowhereBy60Degrees_inBothModes() {
        // A five-pointed star (tips of 36 degrees): before the tips were rounded and the mesh graded to
        // the medial radius its figures folded by 89-92 degrees at the tips, dihedral p99 31-36.
        List<Point2> pts = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            double a = Math.PI / 2 + Math.PI * i / 5, r = i % 2 == 0 ? 120 : 46;
            pts.add(new Point2(350 + r * Math.cos(a), 200 + r * Math.sin(a)));
        }
        Stroke star = Stroke.of(pts);
        for (FigureOptions options : List.of(TEDDY, THESIS)) {
            TriangleMesh m = TeddyPipeline.shape(TestPolygons.flatFigure(star), options).mesh();
            MeshChecker.assertWellFormed(m, "star " + options.inflation().mode());
            MeshQuality q = MeshQuality.of(m);
            assertTrue(q.dihedralMax() <= 60, q.describe());
            assertTrue(q.dihedralP99() <= 20, q.describe());
            assertTrue(q.minAngleP5() >= 25, q.describe());
            assertTrue(m.triangleCount() <= 15_000, q.describe());
            assertEquals(0, q.invertedFaces());
            // The silhouette is the star's (as the figure holds it) but at its corners, rounded by at
            // most 2 % of its size (the wider side of its box).
            Stroke rim = PoissonInflation.rim(TestPolygons.flatFigure(star));
            List<Point2> outline = new ArrayList<>();
            for (int i = 0; i < rim.size(); i++) {
                outline.add(rim.point(i));
            }
            double size = 2 * 120 * Math.cos(Math.toRadians(18));
            for (int v = 0; v < m.vertexCount(); v++) {
                if (m.z(v) == 0) {
                    double off = distanceToPolygon(m.x(v), m.y(v), outline);
                    assertTrue(off <= 0.02 * size + 1e-9, "rim vertex " + v + " is " + off + " off the star");
                }
            }
        }
    }

    private static double distanceToPolygon(double px, double py, List<Point2> pts) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pts.size(); i++) {
            Point2 a = pts.get(i), b = pts.get((i + 1) % pts.size());
            double dx = b.x() - a.x(), dy = b.y() - a.y(), len2 = dx * dx + dy * dy;
            double t = Math.max(0, Math.min(1, ((px - a.x()) * dx + (py - a.y()) * dy) / len2));
            best = Math.min(best, Math.hypot(a.x() + t * dx - px, a.y() + t * dy - py));
        }
        return best;
    }

    /** Twelve random blobs' figures with {@code options}: well formed, dihedral p99 at most 15 and max 40, p5 25, spread 0.35. */
    private static void assertTwelveBlobsMeetTheFigureBounds(FigureOptions options) {
        for (FigureStrokes.Named blob : FigureStrokes.blobs(1, 12)) {
            TriangleMesh m = TeddyPipeline.shape(TestPolygons.flatFigure(blob.stroke()), options).mesh();
            MeshChecker.assertWellFormed(m, blob.name());
            MeshQuality q = MeshQuality.of(m);
            assertTrue(q.dihedralP99() <= 15, blob.name() + ": " + q.describe());
            assertTrue(q.dihedralMax() <= 40, blob.name() + ": " + q.describe());
            assertTrue(q.minAngleP5() >= 25, blob.name() + ": " + q.describe());
            assertTrue(q.edgeSpread() <= 0.35, blob.name() + ": " + q.describe());
            assertEquals(0, q.invertedFaces(), blob.name());
        }
    }

    @Test
    void theThesissModeOnTheDefaultRoute_standsAsHighAsTheThesissArcsAlongTheAxis_onAverage() {
        List<FigureStrokes.Named> strokes = new ArrayList<>(FigureStrokes.samples());
        strokes.addAll(FigureStrokes.blobs(1, 6));
        int measured = 0;
        for (FigureStrokes.Named named : strokes) {
            PlanarFigure figure = TestPolygons.flatFigure(named.stroke());
            // The oracle: the thesis's own chordal heights, raised and B-spline smoothed as its route does.
            InflatedFigure arcs = Inflation.inflate(figure, InflationOptions.DEFAULT);
            TriangleMesh raised = TeddyPipeline.shape(figure, THESIS).inflated().mesh();
            double sum = 0;
            int k = 0;
            for (AxisCurve c : arcs.curves()) {
                // The sleeve: not the two points next to a junction or a terminal fan, which set heights of their own.
                for (int i = 2; i < c.size() - 2; i++) {
                    int p = c.point(i);
                    sum += heightAbove(raised, figure.x(p), figure.y(p)) / arcs.spine()[3 * p + 2];
                    k++;
                }
            }
            if (k == 0) {
                continue;
            }
            assertEquals(1, sum / k, 0.1, named.name() + ": mean ratio of the heights along the axis over " + k + " points");
            measured++;
        }
        assertTrue(measured >= 8, measured + " strokes with a sleeve");
    }

    /** The height of the upper half of a raised figure above (x, y), read on the face over it. */
    private static double heightAbove(TriangleMesh m, double x, double y) {
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
            if (m.z(a) < 0 || m.z(b) < 0 || m.z(c) < 0 || m.z(a) + m.z(b) + m.z(c) == 0) {
                continue;
            }
            double det = (m.y(b) - m.y(c)) * (m.x(a) - m.x(c)) + (m.x(c) - m.x(b)) * (m.y(a) - m.y(c));
            double la = ((m.y(b) - m.y(c)) * (x - m.x(c)) + (m.x(c) - m.x(b)) * (y - m.y(c))) / det;
            double lb = ((m.y(c) - m.y(a)) * (x - m.x(c)) + (m.x(a) - m.x(c)) * (y - m.y(c))) / det;
            double lc = 1 - la - lb;
            if (la >= -1e-9 && lb >= -1e-9 && lc >= -1e-9) {
                return la * m.z(a) + lb * m.z(b) + lc * m.z(c);
            }
        }
        throw new AssertionError("no face above (" + x + ", " + y + ")");
    }
}
