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
            assertContains(join.mesh(), figure, join.spacing(), what + ", the figure");
            assertContains(join.mesh(), moved(part, 0, 0, join.offset()), join.spacing(), what + ", the part where it was placed");
        }
    }

    @Test
    void aGradedFiguresFineTipsStayFineAndSmoothAwayFromTheSeam() {
        // A five-pointed star, whose figure is meshed finer towards its tips, with a small
        // ellipse joined over its middle: the union keeps the tips' grading and lies on the
        // figure's own surface there, so it folds there no more than the figure did (meshed at
        // the union's one length and laid on the grid's extraction, its tips came out a few
        // edges across: a dihedral p99 of 25-27 degrees against the figure's 17).
        int n = 10;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double r = i % 2 == 0 ? 100 : 40, a = Math.PI / 2 + i * Math.PI / 5;
            x[i] = r * Math.cos(a);
            y[i] = r * Math.sin(a);
        }
        TriangleMesh star = TeddyPipeline.build(Stroke.of(x, y, null), -1, true, FigureOptions.DEFAULT).mesh();
        int m = 40;
        double[] ex = new double[m], ey = new double[m];
        for (int i = 0; i < m; i++) {
            ex[i] = 25 * Math.cos(2 * Math.PI * i / m);
            ey[i] = 15 * Math.sin(2 * Math.PI * i / m);
        }
        TriangleMesh part = NewPart.of(Stroke.of(ex, ey, null), -1);
        TriangleMesh union = Joining.join(star, part, JoinDepth.FRONT, Joining.defaultBlend(star)).mesh();
        MeshChecker.assertWellFormed(union, "the star with a boss");
        MeshQuality before = MeshQuality.of(star), after = MeshQuality.of(union);
        assertTrue(after.dihedralP99() < before.dihedralP99() + 3 && after.dihedralMax() < 60,
                "dihedral p99 / max " + after.dihedralP99() + " / " + after.dihedralMax() + ", the star's " + before.dihedralP99() + " / "
                        + before.dihedralMax());
        assertTrue(after.triangles() <= 15_000, after.triangles() + " triangles");
    }

    @Test
    void aPartBesideTheFigureOrOutOfItsDepthIsRefusedInOneLine() {
        InvalidJoinException beside = assertThrows(InvalidJoinException.class,
                () -> Joining.join(SPHERE, moved(SPHERE, 3, 0, 0), JoinDepth.FRONT, 0.05));
        assertTrue(beside.getMessage().contains("does not overlap the figure") && beside.getMessage().contains("seen along z"), beside.getMessage());
        InvalidJoinException apart = assertThrows(InvalidJoinException.class,
                () -> Joining.join(SPHERE, moved(SPHERE, 0.5, 0, 0), JoinDepth.offset(5), 0.05));
        assertTrue(apart.getMessage().contains("does not overlap the figure"), apart.getMessage());
        InvalidJoinException wide = assertThrows(InvalidJoinException.class,
                () -> Joining.join(SPHERE, moved(SPHERE, 0.5, 0, 0), JoinDepth.THROUGH, 5));
        assertTrue(wide.getMessage().contains("blend radius"), wide.getMessage());
        for (InvalidJoinException e : List.of(beside, apart, wide)) {
            assertFalse(e.getMessage().contains("\n"), e.getMessage());
        }
    }

    @Test
    void inFrontThePartStandsOutOfTheFigureTowardsPlusZAndBehindTowardsMinusZ() {
        TriangleMesh small = Icosphere.create(4, 0.5);
        Join front = Joining.join(SPHERE, small, JoinDepth.FRONT, 0.05), back = Joining.join(SPHERE, small, JoinDepth.BACK, 0.05);
        // The small ball's back (z = -0.5) meets the big one's front (z = 1), sunk by a quarter of its thickness (1).
        assertEquals(1.5 - 0.25, front.offset(), 1e-2);
        assertEquals(-1.25, back.offset(), 1e-2);
        assertEquals(1.75, front.mesh().bounds()[5], 0.03);
        assertEquals(-1.75, back.mesh().bounds()[2], 0.03);
        assertEquals(0, Joining.join(SPHERE, small, JoinDepth.THROUGH, 0.05).offset(), 1e-9);
    }

    @Test
    void aPaintedFigureKeepsItsColoursAndTheNewPartIsClay() {
        int red = 0xff0000;
        int[] colours = new int[SPHERE.vertexCount()];
        java.util.Arrays.fill(colours, red);
        Join join = Joining.join(SPHERE.withColors(colours), Icosphere.create(4, 0.5), JoinDepth.FRONT, 0.05);
        TriangleMesh m = join.mesh();
        assertTrue(m.hasColors());
        for (int v = 0; v < m.vertexCount(); v++) {
            if (m.z(v) < 0.5) {
                assertEquals(red, m.color(v), "vertex " + v + " on the figure");
            } else if (m.z(v) > 1.5) {
                assertEquals(org.teddyx.mesh.VertexColors.CLAY, m.color(v), "vertex " + v + " on the new part");
            }
        }
        assertFalse(Joining.join(SPHERE, Icosphere.create(4, 0.5), JoinDepth.FRONT, 0.05).mesh().hasColors(), "no paint, no colours");
    }

    @Test
    void theDepthWordsAreFrontBackThroughOrAPlainNumber() {
        assertEquals(JoinDepth.FRONT, JoinDepth.parse("front"));
        assertEquals(JoinDepth.BACK, JoinDepth.parse("back"));
        assertEquals(JoinDepth.THROUGH, JoinDepth.parse("through"));
        assertEquals(JoinDepth.offset(-2.5), JoinDepth.parse("-2.5"));
        assertEquals(JoinDepth.offset(30), JoinDepth.parse("3e1"));
        for (String bad : new String[] {"sideways", "", "NaN", "Infinity", "1e999", "0x10", "1d", "--5"}) {
            assertEquals(null, JoinDepth.parse(bad), bad);
        }
    }

    /**
     * Every vertex of {@code part}, moved inwards along its normal by {@code tolerance}, lies inside
     * {@code union} (an odd number of its crossings below it): the union holds the part, so its
     * silhouette holds the part's.
     */
    private static void assertContains(TriangleMesh union, TriangleMesh part, double tolerance, String what) {
        ColumnCrossings columns = ColumnCrossings.of(union);
        double[] n = part.vertexNormals();
        int outside = 0;
        for (int v = 0; v < part.vertexCount(); v++) {
            double len = Math.sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
            double x = part.x(v) - tolerance * n[3 * v] / len, y = part.y(v) - tolerance * n[3 * v + 1] / len;
            double z = part.z(v) - tolerance * n[3 * v + 2] / len;
            int below = 0;
            for (double c : columns.at(x, y)) {
                below += c < z ? 1 : 0;
            }
            outside += below % 2 == 0 ? 1 : 0;
        }
        assertEquals(0, outside, what + ": vertices outside the union by more than " + tolerance);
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
