package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;
import org.teddyx.testing.SharedCorpus;

class FoldRepairTest {
    private static int turned(TriangleMesh m) {
        return MeshQuality.of(m).invertedFaces();
    }

    @Test
    void aVertexPushedOverItsRing_isUnfolded_andNothingBeyondItsNeighbourhoodMoves() {
        TriangleMesh ball = Shapes.icosphere(3, 1);
        int v = 0;
        for (int i = 0; i < ball.vertexCount(); i++) {
            if (ball.z(i) > ball.z(v)) {
                v = i;
            }
        }
        double[] p = ball.positions().clone();
        int across = VertexRings.of(ball.triangles(), ball.vertexCount())[v][0];
        for (int k = 0; k < 3; k++) {
            p[3 * v + k] = p[3 * across + k] + 0.6 * (p[3 * across + k] - p[3 * v + k]); // past its neighbour, over its ring
        }
        TriangleMesh dented = ball.withPositions(p);
        assertTrue(turned(dented) > 0, "the vertex pushed over its ring turns faces over");

        TriangleMesh repaired = FoldRepair.repair(dented);
        assertEquals(0, turned(repaired), "no face is left turned over");
        MeshChecker.assertWellFormed(repaired, "the repaired ball");
        // Only vertices within a few rings of the dent move: the rest of the figure is exactly where it was.
        int[][] rings = VertexRings.of(ball.triangles(), ball.vertexCount());
        boolean[] near = new boolean[ball.vertexCount()];
        near[v] = true;
        for (int ring = 0; ring < FoldRepair.MAX_ROUNDS + 1; ring++) {
            boolean[] grown = near.clone();
            for (int u = 0; u < near.length; u++) {
                if (near[u]) {
                    for (int w : rings[u]) {
                        grown[w] = true;
                    }
                }
            }
            near = grown;
            if (ring == 2) {
                break;
            }
        }
        int moved = 0;
        for (int u = 0; u < ball.vertexCount(); u++) {
            boolean same = repaired.x(u) == dented.x(u) && repaired.y(u) == dented.y(u) && repaired.z(u) == dented.z(u);
            if (!same) {
                moved++;
                assertTrue(near[u], "vertex " + u + " is more than three rings from the dent and moved");
            }
        }
        assertTrue(moved > 0);
    }

    @Test
    void aFigureWithoutTurnedFaces_isReturnedAsItIs() {
        TriangleMesh ball = Shapes.icosphere(2, 1);
        assertSame(ball, FoldRepair.repair(ball));
    }

    /**
     * Crowns: a pointed base and two to four deep notches along the top, the shape whose inflated
     * surface folds at its rim, so that the remesher's projection onto it turned faces over.
     */
    private static List<Stroke> crowns(long seed, int count) {
        Random random = new Random(seed);
        List<Stroke> out = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            int spikes = 2 + random.nextInt(3);
            double width = 400 + 300 * random.nextDouble(), depth = 60 + 90 * random.nextDouble();
            List<double[]> points = new ArrayList<>();
            points.add(new double[] {width / 2 + 30 * (random.nextDouble() - 0.5), -350 - 100 * random.nextDouble()});
            for (int s = 0; s <= spikes; s++) {
                double x = width * s / spikes;
                points.add(new double[] {x, 0});
                if (s < spikes) {
                    points.add(new double[] {x + width / spikes / 2, -depth * (0.7 + 0.6 * random.nextDouble())});
                }
            }
            double[] xs = new double[points.size()], ys = new double[points.size()];
            for (int k = 0; k < xs.length; k++) {
                xs[k] = points.get(k)[0];
                ys[k] = points.get(k)[1];
            }
            out.add(Stroke.of(xs, ys, null));
        }
        return out;
    }

    @Test
    void beautifiedFiguresOfNotchedCrowns_haveNoTurnedFace_inEitherInflation() {
        int checked = 0;
        for (Stroke crown : crowns(11, 10)) {
            for (InflationKind kind : InflationKind.values()) {
                TriangleMesh m;
                try {
                    m = TeddyPipeline.build(crown, FigureOptions.DEFAULT.withInflationKind(kind)).mesh();
                } catch (InvalidStrokeException e) {
                    continue;
                }
                MeshChecker.assertWellFormed(m, "the crown's " + kind + " figure");
                MeshQuality q = MeshQuality.of(m);
                assertEquals(0, q.invertedFaces(), "the crown's " + kind + " figure: " + q.describe());
                assertEquals(0, q.zeroAreaFaces(), "the crown's " + kind + " figure");
                checked++;
            }
        }
        assertTrue(checked >= 16, checked + " figures");
    }

    /** The corpus (when it is there): every valid polygon but the two that are beyond any remeshing. */
    @Test
    void beautifiedFiguresOfTheCorpus_haveNoTurnedFace() throws Exception {
        Path dir = SharedCorpus.require("polygons");
        int checked = 0;
        for (FigureStrokes.Named p : FigureStrokes.corpus(dir.getParent().getParent(), 2000)) {
            // deadly_quad is a sliver 3e-7 thick; its figure folds wherever its triangles lie.
            if (p.name().startsWith("deadly_quad")) {
                continue;
            }
            TriangleMesh m;
            try {
                m = TeddyPipeline.build(p.stroke(), FigureOptions.DEFAULT).mesh();
            } catch (InvalidStrokeException e) {
                continue; // the corpus's self-intersecting files
            }
            assertEquals(0, turned(m), p.name());
            checked++;
        }
        assertTrue(checked >= 10, checked + " polygons");
    }
}
