package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.SampleFigure;
import org.teddyx.testing.MeshChecker;

class StrokeToFigureTest {
    private final StrokeToFigure pipeline = new StrokeToFigure();

    private static SketchedStroke ellipse(double cx, double cy, double a, double b, int n) {
        double[] xy = new double[2 * n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            xy[2 * i] = cx + a * Math.cos(t);
            xy[2 * i + 1] = cy + b * Math.sin(t);
        }
        return new SketchedStroke(xy);
    }

    @Test
    void aDrawnStrokeGivesEveryStageAndAWellFormedFigureAsWideAndTallAsTheStroke() throws Exception {
        SketchedStroke s = ellipse(240, 200, 150, 80, 90);
        FigureResult r = pipeline.build(s, FigureParameters.defaults());
        Map<StageOverlay.Stage, StageOverlay> stages = r.byStage();
        assertEquals(StageOverlay.Stage.values().length, stages.size());
        assertEquals(stages.get(StageOverlay.Stage.POLYGON).segmentCount() - 2,
                stages.get(StageOverlay.Stage.CDT).triangleCount(), "a CDT of an n-gon has n - 2 triangles");
        assertTrue(stages.get(StageOverlay.Stage.CHORDAL_AXIS).segmentCount() > 0);
        assertTrue(stages.get(StageOverlay.Stage.PRUNED_TRIANGULATION).triangleCount() > 0);

        TriangleMesh m = r.mesh();
        MeshChecker.assertWellFormed(m, "figure of an ellipse");
        double[] b = m.bounds();
        // The stroke's extent survives (y is negated to stand the figure up); depth comes from elevation.
        assertEquals(300, b[3] - b[0], 300 * 0.02, "width");
        assertEquals(160, b[4] - b[1], 160 * 0.02, "height");
        assertTrue(b[5] - b[2] > 40, "the figure has depth: " + (b[5] - b[2]));
        // The status bar's quality figures, measured on the figure shown.
        assertEquals(MeshQuality.of(m).brief(), r.qualityFigures().orElseThrow());
        assertTrue(r.qualityFigures().get().matches("smallest angle p5 \\d+ deg, dihedral p95 \\d+ / p99 \\d+ / max \\d+ deg, "
                + "edge spread [0-9.]+"), r.qualityFigures().get());
    }

    @Test
    void higherElevationMakesADeeperFigureAndTheModesDiffer() throws Exception {
        SketchedStroke s = ellipse(240, 200, 150, 80, 90);
        FigureParameters p = FigureParameters.defaults().withRefinement(false);
        double d1 = depth(pipeline.build(s, p).mesh());
        double d2 = depth(pipeline.build(s, p.withElevation(2)).mesh());
        assertEquals(2 * d1, d2, 0.02 * d2, "heights scale with the elevation factor");
        double teddy = depth(pipeline.build(s, p.withElevationMode(ElevationMode.TEDDY)).mesh());
        assertFalse(Math.abs(teddy - d1) < 1e-9, "the two elevation rules give different figures");
    }

    @Test
    void aFigureEightIsRefusedWithTheCrossingToMark() {
        int n = 80;
        double[] xy = new double[2 * n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            xy[2 * i] = 240 + 150 * Math.sin(t);
            xy[2 * i + 1] = 200 + 100 * Math.sin(t) * Math.cos(t);
        }
        InvalidStrokeException e = assertThrows(InvalidStrokeException.class,
                () -> pipeline.build(new SketchedStroke(xy), FigureParameters.defaults()));
        assertTrue(e.getMessage().startsWith("it crosses itself"), e.getMessage());
        double[] where = e.where();
        assertNotNull(where, "the crossing is given");
        assertEquals(240, where[0], 3, "a figure eight crosses at its middle");
        assertEquals(200, where[1], 3);
    }

    /** The thesis rejects every self-crossing stroke; the window repairs a pen's overshoot unless told not to. */
    @Test
    void withoutRepairAnOvershootingPenStrokeIsRefusedAtItsCrossingAsTheThesisDoes() throws Exception {
        SketchedStroke overshoot = testStroke("overshoot");
        MeshChecker.assertWellFormed(pipeline.build(overshoot, FigureParameters.defaults()).mesh(), "the repaired overshoot");
        InvalidStrokeException e = assertThrows(InvalidStrokeException.class,
                () -> pipeline.build(overshoot, FigureParameters.defaults().withRepair(false)));
        assertTrue(e.getMessage().startsWith("it crosses itself"), e.getMessage());
        assertNotNull(e.where(), "the crossing is given");
    }

    @Test
    void theThesisTriangulationIsWhatThePadShowsAndWhatIsInflated() throws Exception {
        SketchedStroke blob = testStroke("blob");
        FigureResult exact = pipeline.build(blob, FigureParameters.defaults().withFaithful(true));
        FigureResult thesis = pipeline.build(blob, FigureParameters.defaults().withFaithful(true).withMethod(TriangulationMethod.THESIS));
        StageOverlay exactCdt = exact.byStage().get(StageOverlay.Stage.CDT), thesisCdt = thesis.byStage().get(StageOverlay.Stage.CDT);
        assertEquals(exactCdt.triangleCount(), thesisCdt.triangleCount(), "both triangulate the same polygon");
        assertFalse(Arrays.equals(exactCdt.triangles(), thesisCdt.triangles()), "the pad shows the approximate CDT");
        assertArrayEquals(exact.byStage().get(StageOverlay.Stage.CONVEX_SPLITS).segments(),
                thesis.byStage().get(StageOverlay.Stage.CONVEX_SPLITS).segments(), "from the same convex pieces");
        MeshChecker.assertWellFormed(thesis.mesh(), "the figure of the approximate CDT");
        assertNotEquals(exact.mesh(), thesis.mesh());
    }

    private static SketchedStroke testStroke(String name) throws Exception {
        return new JsonStrokeFiles().open(Path.of(StrokeToFigureTest.class.getResource("/strokes/" + name + ".json").toURI()));
    }

    @Test
    void strokeFilesRoundTripThroughTheJsonFormat(@TempDir Path dir) throws Exception {
        SketchedStroke s = ellipse(100.25, 80.5, 60, 30, 40);
        JsonStrokeFiles files = new JsonStrokeFiles();
        Path f = dir.resolve("s.json");
        files.save(s, f);
        assertEquals(s, files.open(f));
    }

    @Test
    void theOpeningFigureIsTheInflatedSampleAndWellFormed() {
        MeshChecker.assertWellFormed(SampleFigure.mesh(), "the sample figure");
    }

    private static double depth(TriangleMesh m) {
        double[] b = m.bounds();
        return b[5] - b[2];
    }
}
