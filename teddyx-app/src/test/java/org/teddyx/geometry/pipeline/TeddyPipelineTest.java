package org.teddyx.geometry.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.chordal.ChordalAxis;
import org.teddyx.geometry.chordal.Pruning;
import org.teddyx.geometry.disc.DiscInflation;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.MeshChecker;

/** The one front door from a stroke to its figure, each stage computed once and the routes as they say. */
class TeddyPipelineTest {
    private static final Stroke BLOB = TestPolygons.blob(new Random(11), 160, 0.5);

    /** The faithful route is the stages chained by hand, exactly as the thesis runs them. */
    @Test
    void theFaithfulRouteIsTheThesisStagesChainedByHand() {
        FigureOptions options = FigureOptions.DEFAULT.faithful().withInflation(InflationOptions.DEFAULT.withElevation(1.5));
        Figure figure = TeddyPipeline.build(BLOB, -1, true, options);
        Stroke polygon = StrokePreparation.prepare(BLOB, -1, true);
        TriangleMesh byHand = Inflation.inflate(FlatFigures.of(Pruning.of(Triangulator.triangulateValid(polygon, TriangulationMethod.EXACT)).triangulation()),
                options.inflation()).mesh();
        assertArrayEquals(polygon.xs(), figure.polygon().xs());
        assertArrayEquals(byHand.positions(), figure.mesh().positions(), 0);
        assertArrayEquals(byHand.triangles(), figure.mesh().triangles());
        assertArrayEquals(byHand.positions(), figure.inflated().mesh().positions(), 0, "the inflated stage is the figure itself");

        TriangleMesh refinedByHand = QuadricRefiner.refine(byHand, RefineOptions.defaults().withIterations(2));
        TriangleMesh refined = TeddyPipeline.build(BLOB, -1, true, options.withRefinement(true).withRefineIterations(2)).mesh();
        assertArrayEquals(refinedByHand.positions(), refined.positions(), 0);
    }

    /**
     * The 2D stages a figure holds are the ones its 3D stages were made from: the thesis's stages and
     * the initial chordal axis are there only when asked for, and equal what each stage computes by
     * itself from the stage before; the short call is the long one with the default filter and repair.
     */
    @Test
    void theFigureHoldsEveryStageItWasMadeFromEachAsItsOwnStageComputesIt() {
        FigureOptions options = FigureOptions.DEFAULT.faithful().withThesisStages(true);
        Figure figure = TeddyPipeline.build(BLOB, options);
        Figure again = TeddyPipeline.build(BLOB, -1, true, options);
        assertArrayEquals(again.mesh().positions(), figure.mesh().positions(), 0);
        assertArrayEquals(again.mesh().triangles(), figure.mesh().triangles());
        Stroke polygon = StrokePreparation.prepare(BLOB, -1, true);
        assertArrayEquals(polygon.xs(), figure.polygon().xs(), 0);
        Triangulator.Stages stages = Triangulator.stages(polygon);
        assertEquals(triangleSet(stages.flipped()), triangleSet(figure.cdt()));
        assertEquals(stages.diagonals().size(), figure.thesisStages().orElseThrow().diagonals().size());
        assertEquals(ChordalAxis.of(stages.flipped()), figure.initialAxis().orElseThrow());
        Pruning.Result pruning = Pruning.of(stages.flipped());
        assertEquals(pruning.fans().size(), figure.flat().pruning().fans().size());
        assertEquals(pruning.triangulation().triangles(), figure.pruned().triangles());
        assertArrayEquals(FlatFigures.of(pruning.triangulation()).xy(), figure.planar().xy(), 0);
        assertTrue(TeddyPipeline.build(BLOB, FigureOptions.DEFAULT.faithful()).initialAxis().isEmpty(),
                "no initial axis unless the thesis's stages are asked for");
    }

    /** The thesis's own 2D route, kept for the window's overlays, gives the same CDT as the exact one. */
    @Test
    void theThesisStagesGiveTheSameTrianglesAsTheExactCdt() {
        Figure withStages = TeddyPipeline.build(BLOB, -1, true, FigureOptions.DEFAULT.faithful().withThesisStages(true));
        Figure without = TeddyPipeline.build(BLOB, -1, true, FigureOptions.DEFAULT.faithful());
        assertTrue(withStages.thesisStages().isPresent());
        assertTrue(without.thesisStages().isEmpty());
        assertTrue(withStages.thesisStages().get().diagonals().size() > 0, "a wobbly blob is split into convex pieces");
        assertEquals(triangleSet(without.cdt()), triangleSet(withStages.cdt()));
        assertEquals(triangleSet(Triangulator.triangulateValid(without.polygon(), TriangulationMethod.EXACT)),
                triangleSet(without.cdt()));
        assertEquals(without.mesh().triangleCount(), withStages.mesh().triangleCount());
    }

    /** The default route beautifies: every measure of the figure's quality is better than the faithful route's. */
    @Test
    void theDefaultRouteIsBeautifiedAndBetterShapedThanTheFaithfulOne() {
        Figure beautified = TeddyPipeline.build(BLOB, -1, true, FigureOptions.DEFAULT);
        Figure faithful = TeddyPipeline.build(BLOB, -1, true, FigureOptions.DEFAULT.faithful());
        MeshChecker.assertWellFormed(beautified.mesh(), "the beautified blob");
        MeshQuality b = MeshQuality.of(beautified.mesh()), f = MeshQuality.of(faithful.mesh());
        assertEquals(0, b.zeroAreaFaces());
        assertEquals(0, b.invertedFaces());
        assertEquals(0, b.genus());
        assertTrue(b.minAngleP5() >= 25 && b.minAngleP5() > f.minAngleP5(), b + " against " + f);
        assertTrue(b.dihedralP95() < f.dihedralP95() && b.dihedralMax() < f.dihedralMax(), b + " against " + f);
        assertTrue(b.edgeSpread() <= 0.35 && b.edgeSpread() < f.edgeSpread(), b + " against " + f);
        double inflatedVolume = MeshQuality.volume(beautified.inflated().mesh());
        assertEquals(inflatedVolume, b.volume(), 0.002 * inflatedVolume, "the fairing keeps the volume of the surface it remeshed");
        // ... which stands as high as the thesis's arcs along the axis (DiscInflationTest) with a rounder
        // rim than their quarter ellipses, so a little more volume (8 % on this blob).
        assertTrue(inflatedVolume > f.volume() && inflatedVolume < 1.1 * f.volume(), inflatedVolume + " against " + f.volume());
        // The stages before the 3D half are the same on both routes; the beautified one raises the
        // figure from the medial radius in the thesis's proportions.
        assertArrayEquals(faithful.planar().xy(), beautified.planar().xy(), 0);
        TriangleMesh disc = DiscInflation.inflate(faithful.planar(), InflationOptions.DEFAULT.elevation(), ElevationMode.THESIS);
        assertArrayEquals(disc.positions(), beautified.inflated().mesh().positions(), 0);
    }

    @Test
    void anInvalidStrokeSaysWhyBeforeAnyWork() {
        Stroke eight = Stroke.of(new double[] {0, 10, 10, 0}, new double[] {0, 10, 0, 10}, null);
        InvalidStrokeException e = assertThrows(InvalidStrokeException.class,
                () -> TeddyPipeline.build(eight, 0, false, FigureOptions.DEFAULT));
        assertTrue(e.getMessage().contains("cross"), e.getMessage());
    }

    @Test
    void theOptionsDescribeTheRouteForTheObjHeader() {
        assertEquals("beautified", FigureOptions.DEFAULT.describe().get("route"));
        assertTrue(FigureOptions.DEFAULT.describe().get("remeshing").startsWith("isotropic"));
        assertEquals("faithful", FigureOptions.DEFAULT.faithful().describe().get("route"));
        assertTrue(!FigureOptions.DEFAULT.faithful().describe().containsKey("remeshing"));
        assertEquals("off", FigureOptions.DEFAULT.describe().get("refinement"));
        assertEquals(List.of("faithful", "beautified"), List.of(Route.FAITHFUL.word(), Route.BEAUTIFIED.word()));
        assertEquals(Route.FAITHFUL, Route.of("faithful"));
        assertThrows(IllegalArgumentException.class, () -> Route.of("pretty"));
    }

    private static Set<List<Double>> triangleSet(Triangulation t) {
        Set<List<Double>> out = new HashSet<>();
        for (Triangle tri : t.triangles()) {
            double[][] c = new double[3][];
            for (int k = 0; k < 3; k++) {
                c[k] = new double[] {t.points().get(tri.corner(k)).x(), t.points().get(tri.corner(k)).y()};
            }
            // Each triangle by its corners' coordinates from its lexicographically least corner, turning the same way.
            int first = 0;
            for (int k = 1; k < 3; k++) {
                if (c[k][0] < c[first][0] || (c[k][0] == c[first][0] && c[k][1] < c[first][1])) {
                    first = k;
                }
            }
            out.add(List.of(c[first][0], c[first][1], c[(first + 1) % 3][0], c[(first + 1) % 3][1], c[(first + 2) % 3][0],
                    c[(first + 2) % 3][1]));
        }
        return out;
    }
}
