package org.teddyx.geometry.extrusion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

class ExtrusionTest {
    private static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);

    @Test
    void randomBasesAndSilhouettesOverInflatedBlobsGiveAClosedGenusZeroFigureThatGrowsAndReachesAsFarAsTheSilhouette() {
        Random random = new Random(5);
        for (FigureStrokes.Named blob : FigureStrokes.blobs(13, 8)) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            boolean back = random.nextBoolean();
            Drawn drawn = Drawn.random(random, figure, back);
            Extruded e = Extrusion.extrude(figure, drawn.baseX, drawn.baseY, drawn.silX, drawn.silY, back);
            String what = blob.name() + (back ? " (back)" : " (front)");
            MeshQuality q = MeshQuality.of(e.mesh());
            System.out.println(what + ": " + q.describe() + " reach " + e.reach() + " drawn " + drawn.reach);
            MeshChecker.assertWellFormed(e.mesh(), what + " extruded");
            double v0 = MeshQuality.volume(figure), v1 = MeshQuality.volume(e.mesh());
            assertTrue(v1 > v0, what + ": the volume grows, " + v0 + " -> " + v1);
            double size = diagonal(figure);
            double reach = drawn.partReach(e);
            assertEquals(drawn.reach, reach, 0.05 * size, what + ": the new part reaches as far as the silhouette");
        }
    }

    @Test
    void aBaseLoopThatMissesTheFigureCrossesItsOutlineOrItselfIsRefusedInOneLine() {
        double[] sx = {-0.2, 0, 0.2}, sy = {0, 1, 0};
        InvalidExtrusionException misses = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, circleX(3, 0, 0.2), circleY(3, 0, 0.2), sx, sy, false));
        assertTrue(misses.getMessage().contains("misses the figure"), misses.getMessage());
        InvalidExtrusionException outline = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, circleX(0.9, 0, 0.3), circleY(0.9, 0, 0.3), sx, sy, false));
        assertTrue(outline.getMessage().contains("crosses the figure's outline"), outline.getMessage());
        InvalidExtrusionException itself = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, new double[] {-0.2, 0.2, 0.2, -0.2}, new double[] {-0.2, 0.2, -0.2, 0.2}, sx, sy, false));
        assertTrue(itself.getMessage().contains("crosses itself"), itself.getMessage());
        for (InvalidExtrusionException e : List.of(misses, outline, itself)) {
            assertTrue(!e.getMessage().contains("\n"), "one line: " + e.getMessage());
        }
    }

    @Test
    void aSilhouetteAwayFromTheBaseOrCrossingItselfIsRefusedInOneLine() {
        double[] bx = circleX(0, 0, 0.3), by = circleY(0, 0, 0.3);
        InvalidExtrusionException away = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {0.5, 0.7, 0.9}, new double[] {0, 0.5, 0}, false));
        assertTrue(away.getMessage().contains("must start and end at the base loop"), away.getMessage());
        InvalidExtrusionException crossing = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {-0.3, 0.3, -0.3, 0.3}, new double[] {0, 0.6, 0.6, 0}, false));
        assertTrue(crossing.getMessage().contains("crosses itself"), crossing.getMessage());
        InvalidExtrusionException flat = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {-0.3, 0.3}, new double[] {0, 0}, false));
        assertTrue(flat.getMessage().contains("three distinct points"), flat.getMessage());
        for (InvalidExtrusionException e : List.of(away, crossing, flat)) {
            assertTrue(!e.getMessage().contains("\n"), "one line: " + e.getMessage());
        }
    }

    static double diagonal(TriangleMesh m) {
        double[] b = m.bounds();
        return Math.sqrt(Math.pow(b[3] - b[0], 2) + Math.pow(b[4] - b[1], 2) + Math.pow(b[5] - b[2], 2));
    }

    static double[] circleX(double cx, double cy, double r) {
        double[] x = new double[48];
        for (int i = 0; i < x.length; i++) {
            x[i] = cx + r * Math.cos(2 * Math.PI * i / x.length);
        }
        return x;
    }

    static double[] circleY(double cx, double cy, double r) {
        double[] y = new double[48];
        for (int i = 0; i < y.length; i++) {
            y[i] = cy + r * Math.sin(2 * Math.PI * i / y.length);
        }
        return y;
    }
}
