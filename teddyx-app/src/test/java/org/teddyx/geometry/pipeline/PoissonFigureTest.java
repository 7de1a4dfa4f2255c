package org.teddyx.geometry.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

/** The pipeline with the Poisson inflation: both routes, the samples, test strokes and random blobs. */
class PoissonFigureTest {
    private static final FigureOptions POISSON = FigureOptions.DEFAULT.withInflationKind(InflationKind.POISSON);

    @Test
    void everyPoissonFigureIsClosedManifoldAndOfBoundedSize_onBothRoutes() throws Exception {
        List<FigureStrokes.Named> strokes = new ArrayList<>(FigureStrokes.samples());
        strokes.addAll(FigureStrokes.testStrokes());
        strokes.addAll(FigureStrokes.blobs(29, 12));
        for (FigureStrokes.Named s : strokes) {
            for (FigureOptions options : List.of(POISSON, POISSON.faithful())) {
                Figure f;
                try {
                    f = TeddyPipeline.build(s.stroke(), -1, true, options);
                } catch (InvalidStrokeException e) {
                    continue;
                }
                MeshChecker.assertWellFormed(f.mesh(), s.name() + " " + options.route().word());
                assertTrue(f.mesh().triangleCount() <= 15_000, s.name() + ": " + f.mesh().triangleCount());
                assertTrue(Double.isNaN(f.inflated().roughness()), "no axis, no roughness along it");
            }
        }
    }

    @Test
    void theBeautifiedPoissonFigureHasWellShapedTrianglesAndKeepsTheVolume() {
        for (FigureStrokes.Named s : FigureStrokes.samples()) {
            Figure raw = TeddyPipeline.build(s.stroke(), -1, true, POISSON.faithful());
            Figure beautified = TeddyPipeline.build(s.stroke(), -1, true, POISSON);
            MeshQuality q = MeshQuality.of(beautified.mesh());
            assertTrue(q.minAngleP5() >= 25, s.name() + ": " + q.describe());
            assertTrue(q.edgeSpread() <= 0.35, s.name() + ": " + q.describe());
            double v0 = MeshQuality.volume(raw.mesh()), v1 = MeshQuality.volume(beautified.mesh());
            assertEquals(v0, v1, 0.01 * v0, s.name() + ": the fairing keeps the volume");
        }
    }

    @Test
    void aCircleStrokeBecomesASphere_onBothRoutes() {
        for (FigureOptions options : List.of(POISSON.faithful(), POISSON)) {
            TriangleMesh m = TeddyPipeline.build(FigureStrokes.circle(120, 100), -1, true, options).mesh();
            double worst = 0;
            for (int v = 0; v < m.vertexCount(); v++) {
                worst = Math.max(worst, Math.abs(Math.sqrt(m.x(v) * m.x(v) + m.y(v) * m.y(v) + m.z(v) * m.z(v)) - 100) / 100);
            }
            assertTrue(worst < 0.01, options.route().word() + ": max radial error " + worst);
        }
    }

    @Test
    void theOptionsSayWhichInflation() {
        assertEquals("poisson", POISSON.describe().get("inflation"));
        assertEquals("chordal", FigureOptions.DEFAULT.describe().get("inflation"));
        assertFalse(POISSON.describe().containsKey("roundness"), "the chordal inflation's parameters are not the Poisson one's");
    }
}
