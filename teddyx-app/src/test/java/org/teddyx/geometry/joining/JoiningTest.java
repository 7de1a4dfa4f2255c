package org.teddyx.geometry.joining;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.MeshChecker;

class JoiningTest {
    private static final TriangleMesh SPHERE = Icosphere.create(5, 1.0);

    @Test
    void twoOverlappingBallsJoinToTheVolumeOfTheirAnalyticUnion() {
        for (double d : new double[] {0.6, 1.2, 1.7}) {
            Join join = Joining.join(SPHERE, moved(SPHERE, d, 0, 0), JoinDepth.offset(0), 0);
            MeshChecker.assertWellFormed(join.mesh(), "two unit balls " + d + " apart");
            // Two balls of radius r at distance d overlap in a lens of volume pi (4r + d)(2r - d)^2 / 12.
            double ball = 4.0 / 3 * Math.PI, lens = Math.PI * (4 + d) * (2 - d) * (2 - d) / 12;
            assertEquals(2 * ball - lens, MeshQuality.volume(join.mesh()), 0.02 * (2 * ball - lens), "balls " + d + " apart");
        }
    }

    @Test
    void theBlendOnlyAddsVolumeAtTheSeam() {
        TriangleMesh other = moved(SPHERE, 1.2, 0, 0);
        double sharp = MeshQuality.volume(Joining.join(SPHERE, other, JoinDepth.offset(0), 0).mesh());
        Join blended = Joining.join(SPHERE, other, JoinDepth.offset(0), 0.3);
        MeshChecker.assertWellFormed(blended.mesh(), "two balls blended");
        double v = MeshQuality.volume(blended.mesh());
        assertTrue(v > sharp * 1.002 && v < sharp * 1.1, "the blend fills the crease: " + sharp + " -> " + v);
    }

    @Test
    void randomBlobsJoinAtEveryDepthIntoOneClosedOutwardGenusZeroSurfaceBetweenTheVolumeBounds() {
        Random random = new Random(3);
        List<JoinDepth> depths = List.of(JoinDepth.FRONT, JoinDepth.BACK, JoinDepth.THROUGH, JoinDepth.offset(30));
        for (int trial = 0; trial < 8; trial++) {
            JoinDepth depth = depths.get(trial % depths.size());
            TriangleMesh figure = figure(TestPolygons.blob(random, 60 + random.nextInt(120), 0.3), 1, 0, 0);
            double scale = 0.35 + 0.4 * random.nextDouble();
            TriangleMesh part = figure(TestPolygons.blob(random, 60 + random.nextInt(120), 0.3), scale,
                    (random.nextDouble() - 0.5) * 300, (random.nextDouble() - 0.5) * 300);
            String what = "trial " + trial + " (" + depth.word() + ", part scaled " + scale + ")";
            Join join = Joining.join(figure, part, depth, Joining.defaultBlend(figure));
            MeshChecker.assertWellFormed(join.mesh(), what);
            double vf = MeshQuality.volume(figure), vp = MeshQuality.volume(part), v = MeshQuality.volume(join.mesh());
            assertTrue(v >= 0.99 * Math.max(vf, vp), what + ": volume " + v + " under the larger part's " + Math.max(vf, vp));
            assertTrue(v <= 1.01 * (vf + vp), what + ": volume " + v + " over the sum " + (vf + vp));
            assertTrue(join.mesh().triangleCount() < 20_000, what + ": " + join.mesh().triangleCount() + " triangles");
        }
    }

    /** The figure of a stroke, scaled about (400, 300) and moved by (dx, dy). */
    private static TriangleMesh figure(Stroke s, double scale, double dx, double dy) {
        double[] x = s.xs(), y = s.ys();
        for (int i = 0; i < x.length; i++) {
            x[i] = 400 + scale * (x[i] - 400) + dx;
            y[i] = 300 + scale * (y[i] - 300) + dy;
        }
        return TeddyPipeline.build(Stroke.of(x, y, null), FigureOptions.DEFAULT).mesh();
    }

    private static TriangleMesh moved(TriangleMesh m, double dx, double dy, double dz) {
        double[] p = m.positions();
        for (int v = 0; v < m.vertexCount(); v++) {
            p[3 * v] += dx;
            p[3 * v + 1] += dy;
            p[3 * v + 2] += dz;
        }
        return m.withPositions(p);
    }
}
