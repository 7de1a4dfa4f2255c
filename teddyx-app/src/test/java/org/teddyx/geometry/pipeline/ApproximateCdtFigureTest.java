package org.teddyx.geometry.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.Samples;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;
import org.teddyx.testing.SharedCorpus;

/**
 * The figure made as the thesis made it, from its approximate CDT (convex split, divide-and-conquer
 * Delaunay per piece, joined, no flips): a valid triangulation of the polygon but not a Delaunay
 * one, which pruning, fanning and inflation must take all the same.
 */
class ApproximateCdtFigureTest {
    private static final FigureOptions FAITHFUL = FigureOptions.DEFAULT.faithful().withMethod(TriangulationMethod.THESIS);
    private static final FigureOptions BEAUTIFIED = FigureOptions.DEFAULT.withMethod(TriangulationMethod.THESIS);

    @Test
    void theApproximateCdtGivesAClosedManifoldFigureOnTheSamplesAndRandomStrokesOnBothRoutes() throws Exception {
        List<FigureStrokes.Named> strokes = new ArrayList<>(FigureStrokes.samples());
        strokes.addAll(FigureStrokes.testStrokes());
        strokes.addAll(FigureStrokes.blobs(23, 16));
        int notDelaunay = 0;
        for (FigureStrokes.Named s : strokes) {
            Stroke polygon;
            try {
                polygon = StrokePreparation.prepare(s.stroke(), -1, true);
            } catch (InvalidStrokeException e) {
                continue; // the figure-eight test stroke, refused before triangulation
            }
            if (Triangulator.stages(polygon).flips() > 0) {
                notDelaunay++;
            }
            for (FigureOptions options : List.of(FAITHFUL, BEAUTIFIED)) {
                MeshChecker.assertWellFormed(TeddyPipeline.ofPolygon(polygon, options).mesh(), s.name() + " (" + options.route() + ")");
            }
        }
        assertEquals(4 + 3 + 16, notDelaunay, "every one of these strokes' approximate CDTs needs flips");
    }

    /**
     * Spiky random stars give the approximate CDT its worst triangles. The thesis's own figure
     * (the inflation, here unsmoothed too) stays closed, manifold and free of self-intersections;
     * the beautified route is left out: its remeshing crosses itself on some such stars whichever
     * the triangulation (docs/inflation.md).
     */
    @Test
    void spikyRandomStarsGiveAClosedManifoldFigureOfTheApproximateCdt() {
        Random random = new Random(5);
        for (int i = 0; i < 40; i++) {
            Stroke polygon = StrokePreparation.prepare(TestPolygons.star(random, 8 + random.nextInt(80), 0.3, 100), -1, true);
            for (FigureOptions options : List.of(FAITHFUL, FAITHFUL.withInflation(
                    FAITHFUL.inflation().withRoundness(0).withSmoothing(Smoothing.NONE)))) {
                MeshChecker.assertWellFormed(TeddyPipeline.ofPolygon(polygon, options).mesh(), "star " + i + " " + options.inflation());
            }
        }
    }

    /** The corpus's polygons (when the corpus is there), on the thesis's own route: its beautified one folds on a few whichever the CDT. */
    @Test
    void theCorpusPolygonsGiveAClosedManifoldFigureOfTheApproximateCdt() throws Exception {
        Path dir = SharedCorpus.require("polygons");
        List<FigureStrokes.Named> polygons = FigureStrokes.corpus(dir.getParent().getParent(), 2000);
        for (FigureStrokes.Named p : polygons) {
            Stroke polygon;
            try {
                polygon = StrokePreparation.prepare(p.stroke(), 0, true);
            } catch (InvalidStrokeException e) {
                continue; // the corpus's self-intersecting files
            }
            MeshChecker.assertWellFormed(TeddyPipeline.ofPolygon(polygon, FAITHFUL).mesh(), p.name());
        }
        assertTrue(polygons.size() >= 10, polygons.size() + " polygons");
    }

    @Test
    void whereTheApproximateCdtNeedsFlipsTheFigureIsMadeFromItAndDiffersFromTheExactOne() {
        for (Stroke raw : List.of(Samples.stroke("ten-point"), Samples.stroke("teddy"), TestPolygons.blob(new Random(11), 160, 0.5))) {
            Stroke polygon = StrokePreparation.prepare(raw, -1, true);
            Triangulator.Stages stages = Triangulator.stages(polygon);
            assertTrue(stages.flips() > 0);
            assertFalse(locallyDelaunay(stages.approximate()), "Lawson flips an edge only where the in-circle test fails");
            Figure thesis = TeddyPipeline.ofPolygon(polygon, FAITHFUL);
            Figure exact = TeddyPipeline.ofPolygon(polygon, FAITHFUL.withMethod(TriangulationMethod.EXACT));
            assertEquals(triangleSet(stages.approximate()), triangleSet(thesis.cdt()), "the figure starts from the approximate CDT");
            assertNotEquals(triangleSet(exact.cdt()), triangleSet(thesis.cdt()));
            assertTrue(locallyDelaunay(exact.cdt()));
            assertNotEquals(faceSet(exact.mesh()), faceSet(thesis.mesh()), "another triangulation, another figure");
        }
    }

    @Test
    void whereNoFlipIsNeededTheApproximateCdtIsTheExactOneAndSoIsTheFigure() {
        List<Stroke> noFlips = List.of(FigureStrokes.circle(120, 100), dentedCircle(), star());
        for (Stroke raw : noFlips) {
            Stroke polygon = StrokePreparation.prepare(raw, 0, false);
            Triangulator.Stages stages = Triangulator.stages(polygon);
            assertEquals(0, stages.flips());
            for (FigureOptions options : List.of(FAITHFUL, BEAUTIFIED)) {
                Figure thesis = TeddyPipeline.ofPolygon(polygon, options);
                Figure exact = TeddyPipeline.ofPolygon(polygon, options.withMethod(TriangulationMethod.EXACT));
                assertEquals(triangleSet(exact.cdt()), triangleSet(thesis.cdt()));
                // The window's exact figure comes from the flipped stages: with no flip, the very same triangles in the same order.
                Figure windowExact = TeddyPipeline.ofPolygon(polygon, options.withMethod(TriangulationMethod.EXACT).withThesisStages(true));
                assertEquals(windowExact.mesh(), thesis.mesh());
            }
            // On the faithful route the figure is the exact route's to rounding (the two routes list
            // the same triangles in another order, so centroids and midpoints may round otherwise).
            TriangleMesh thesis = TeddyPipeline.ofPolygon(polygon, FAITHFUL).mesh();
            TriangleMesh exact = TeddyPipeline.ofPolygon(polygon, FAITHFUL.withMethod(TriangulationMethod.EXACT)).mesh();
            assertEquals(roundedFaceSet(exact), roundedFaceSet(thesis));
        }
        // A convex stroke is one piece, whose Delaunay triangulation both routes list alike: bit for bit.
        Stroke circle = StrokePreparation.prepare(FigureStrokes.circle(120, 100), 0, false);
        assertArrayEquals(TeddyPipeline.ofPolygon(circle, FigureOptions.DEFAULT).mesh().positions(),
                TeddyPipeline.ofPolygon(circle, BEAUTIFIED).mesh().positions(), 0);
    }

    @Test
    void theWindowsRouteWithItsStagesMakesTheSameThesisFigureAndTheOptionsSayWhichTriangulation() {
        Stroke polygon = StrokePreparation.prepare(Samples.stroke("bean"), -1, true);
        Figure plain = TeddyPipeline.ofPolygon(polygon, FAITHFUL);
        Figure staged = TeddyPipeline.ofPolygon(polygon, FAITHFUL.withThesisStages(true));
        assertEquals(plain.mesh(), staged.mesh());
        assertEquals(triangleSet(staged.thesisStages().orElseThrow().approximate()), triangleSet(staged.cdt()));

        assertEquals(TriangulationMethod.EXACT, FigureOptions.DEFAULT.method(), "the exact CDT stays the default");
        assertEquals("exact", FigureOptions.DEFAULT.describe().get("triangulation"));
        assertEquals("thesis", FAITHFUL.describe().get("triangulation"));
        assertEquals("triangulation", FAITHFUL.describe().keySet().iterator().next(), "the 2D step first");
    }

    /** Whether every interior edge passes the in-circle test against the opposite corner (robust predicates). */
    private static boolean locallyDelaunay(Triangulation t) {
        List<Triangle> tris = t.triangles();
        for (Triangle a : tris) {
            for (Triangle b : tris) {
                for (int i = 0; i < 3; i++) {
                    int p = a.corner(i), q = a.corner((i + 1) % 3);
                    for (int j = 0; j < 3; j++) {
                        if (b.corner(j) == q && b.corner((j + 1) % 3) == p) {
                            int opposite = b.corner((j + 2) % 3);
                            double[] pa = xy(t, a.corner(0)), pb = xy(t, a.corner(1)), pc = xy(t, a.corner(2)), pd = xy(t, opposite);
                            if (Predicates.incircle(pa[0], pa[1], pb[0], pb[1], pc[0], pc[1], pd[0], pd[1]) > 0) {
                                return false;
                            }
                        }
                    }
                }
            }
        }
        return true;
    }

    private static double[] xy(Triangulation t, int i) {
        return new double[] {t.points().get(i).x(), t.points().get(i).y()};
    }

    /** A circle of 24 points with one pulled in: two convex pieces, and their joined triangulations are Delaunay. */
    private static Stroke dentedCircle() {
        int n = 24;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double r = i == 0 ? 60 : 100, a = 2 * Math.PI * i / n + 0.001 * i;
            x[i] = r * Math.cos(a);
            y[i] = r * Math.sin(a);
        }
        return Stroke.of(x, y, null);
    }

    /** A five-pointed star, a little irregular: four convex pieces, no flip. */
    private static Stroke star() {
        double[] x = new double[10], y = new double[10];
        for (int i = 0; i < 10; i++) {
            double r = i % 2 == 0 ? 100 : 45, a = Math.PI / 2 + i * Math.PI / 5 + 0.01 * i;
            x[i] = r * Math.cos(a);
            y[i] = r * Math.sin(a);
        }
        return Stroke.of(x, y, null);
    }

    private static Set<Set<Integer>> triangleSet(Triangulation t) {
        Set<Set<Integer>> out = new HashSet<>();
        for (Triangle tri : t.triangles()) {
            out.add(Set.of(tri.a(), tri.b(), tri.c()));
        }
        return out;
    }

    private static Set<List<Double>> faceSet(TriangleMesh m) {
        return faces(m, 0);
    }

    private static Set<List<Double>> roundedFaceSet(TriangleMesh m) {
        return faces(m, 1e6);
    }

    /** Each face as its corners' coordinates (rounded to 1/scale when scale is positive), from its least corner. */
    private static Set<List<Double>> faces(TriangleMesh m, double scale) {
        Set<List<Double>> out = new HashSet<>();
        int[] f = m.triangles();
        for (int t = 0; t < f.length; t += 3) {
            List<List<Double>> corners = new ArrayList<>();
            for (int k = 0; k < 3; k++) {
                int v = f[t + k];
                corners.add(List.of(round(m.x(v), scale), round(m.y(v), scale), round(m.z(v), scale)));
            }
            int first = 0;
            for (int k = 1; k < 3; k++) {
                if (compare(corners.get(k), corners.get(first)) < 0) {
                    first = k;
                }
            }
            List<Double> face = new ArrayList<>();
            for (int k = 0; k < 3; k++) {
                face.addAll(corners.get((first + k) % 3));
            }
            out.add(face);
        }
        return out;
    }

    private static double round(double v, double scale) {
        return scale > 0 ? Math.round(v * scale) / scale : v;
    }

    private static int compare(List<Double> a, List<Double> b) {
        for (int i = 0; i < a.size(); i++) {
            int c = Double.compare(a.get(i), b.get(i));
            if (c != 0) {
                return c;
            }
        }
        return 0;
    }
}
