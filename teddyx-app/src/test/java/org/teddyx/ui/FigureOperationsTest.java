package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.geometry.cutting.InvalidCutException;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.CameraMatrices;
import org.teddyx.render.ViewFrame;
import org.teddyx.render.ViewPose;
import org.teddyx.testing.MeshChecker;

/** Teddy's operations over the view, without a window: the stroke is where the camera shows it. */
class FigureOperationsTest {
    private static final int W = 500, H = 400;

    private static CameraMatrices camera(TriangleMesh m, boolean orthographic) {
        return CameraMatrices.fit(m.bounds(), ViewPose.threeQuarter(), W, H, orthographic);
    }

    @Test
    void theViewFrameKeepsEveryLengthAndItsInverseGivesTheFigureBack() {
        TriangleMesh ball = Shapes.icosphere(3, 2);
        ViewFrame frame = ViewFrame.of(camera(ball, true));
        TriangleMesh seen = frame.toView(ball);
        assertEquals(MeshQuality.volume(ball), MeshQuality.volume(seen), 1e-9, "a rotation and a translation keep the volume");
        assertArrayEquals(ball.positions(), frame.fromView(seen).positions(), 1e-12);
        assertArrayEquals(ball.triangles(), seen.triangles());
    }

    @Test
    void aPerspectiveViewIsRefused_forItsStrokeWouldBeAFanNotAFence() {
        TriangleMesh ball = Shapes.icosphere(2, 1);
        assertThrows(IllegalArgumentException.class, () -> ViewFrame.of(camera(ball, false)));
    }

    @Test
    void aStrokeAcrossABall_cutsItAlongTheLineSeenOnScreen_intoTheCapsOfThatPlane() {
        TriangleMesh ball = Shapes.icosphere(5, 1);
        CameraMatrices cam = camera(ball, true);
        // The ball's centre is the pane's; a line a fifth of the ball's screen radius above it.
        double[] c = new double[4];
        cam.project(0, 0, 0, W, H, c);
        double[] edge = new double[4];
        double radiusPixels = ViewFrame.of(cam).pixelsPerUnit(H);
        double lineY = H - c[1] - 0.2 * radiusPixels;
        double[] px = {0, W / 2.0, W}, py = {lineY, lineY, lineY};
        FigureOperations.Applied larger = FigureOperations.apply(FigureOperations.Operation.CUT, ball, px, py, cam, W, H, false);
        FigureOperations.Applied smaller = FigureOperations.apply(FigureOperations.Operation.CUT, ball, px, py, cam, W, H, true);
        MeshChecker.assertWellFormed(larger.after(), "the larger part");
        MeshChecker.assertWellFormed(smaller.after(), "the smaller part");
        // A plane at height h above the centre of a unit ball leaves a cap of height 1 - h, of volume pi (1 - h)^2 (2 + h) / 3.
        double h = 0.2, whole = MeshQuality.volume(ball);
        double cap = Math.PI * (1 - h) * (1 - h) * (2 + h) / 3 / (4 * Math.PI / 3);
        assertEquals(cap, MeshQuality.volume(smaller.after()) / whole, 0.02, "the smaller part is the cap above the line");
        assertEquals(1 - cap, MeshQuality.volume(larger.after()) / whole, 0.02, "the larger part is the rest");
        // On screen, the smaller part lies above the line and the larger below it (the rounded rim within 2 % of the ball).
        for (int v = 0; v < smaller.after().vertexCount(); v++) {
            cam.project(smaller.after().x(v), smaller.after().y(v), smaller.after().z(v), W, H, edge);
            assertTrue(H - edge[1] < lineY + 0.02 * radiusPixels, "vertex " + v + " of the cap lies above the line");
        }
    }

    @Test
    void aSilhouetteLeavingTheLoop_pullsAPartOut_andOneKeptInsideIt_digsACavityTowardsTheBall() {
        TriangleMesh ball = Shapes.icosphere(4, 1);
        CameraMatrices cam = camera(ball, true);
        double[] c = new double[4];
        cam.project(0, 0, 0, W, H, c);
        double cx = c[0], cy = H - c[1], px = ViewFrame.of(cam).pixelsPerUnit(H), r = 0.3 * px;
        double[][] loop = new double[2][48];
        for (int i = 0; i < 48; i++) {
            loop[0][i] = cx + r * Math.cos(2 * Math.PI * i / 48);
            loop[1][i] = cy + r * Math.sin(2 * Math.PI * i / 48);
        }
        // Both from the loop's left to its right: one rising 0.5 above it, one dipping 0.2 into it.
        double[][] out = new double[2][31], in = new double[2][31];
        for (int i = 0; i <= 30; i++) {
            double t = Math.PI * i / 30;
            out[0][i] = in[0][i] = cx - r * Math.cos(t);
            out[1][i] = cy - 0.5 * px * Math.sin(t) - r;
            in[1][i] = cy + 0.2 * px * Math.sin(t);
        }
        out[1][0] = out[1][30] = cy;
        FigureOperations.Applied pulled = FigureOperations.extruded(ball, loop, cam, out, cam, W, H);
        FigureOperations.Applied dug = FigureOperations.extruded(ball, loop, cam, in, cam, W, H);
        MeshChecker.assertWellFormed(pulled.after(), "the ball with a part");
        MeshChecker.assertWellFormed(dug.after(), "the ball with a cavity");
        double v = MeshQuality.volume(ball);
        assertTrue(MeshQuality.volume(pulled.after()) > v, "a part adds volume");
        assertTrue(MeshQuality.volume(dug.after()) < v, "a cavity takes volume away");
        assertTrue(dug.status().startsWith("Dug a cavity"), dug.status());
        assertEquals("dug", dug.verb());
        assertEquals("extruded", pulled.verb());
    }

    @Test
    void aSilhouetteDrawnAfterTurningTheFigureSideOn_pullsAPartOutAsFarAsDrawn_orDigsOneIn() {
        TriangleMesh ball = Shapes.icosphere(4, 1);
        CameraMatrices cam = camera(ball, true);
        ViewFrame frame = ViewFrame.of(cam);
        double[] c = new double[4];
        cam.project(0, 0, 0, W, H, c);
        double cx = c[0] - 0.5, cy = H - c[1] - 0.5, px = frame.pixelsPerUnit(H), r = 0.3 * px;
        double[][] loop = new double[2][48];
        for (int i = 0; i < 48; i++) {
            loop[0][i] = cx + r * Math.cos(2 * Math.PI * i / 48);
            loop[1][i] = cy + r * Math.sin(2 * Math.PI * i / 48);
        }
        // The loop faces the first view's eye; its rim lies sqrt(1 - 0.09) out from the centre.
        double[] o = frame.pointFromView(0, 0, 0), f = frame.pointFromView(0, 0, 1), x = frame.pointFromView(0, 1, 0);
        double[] facing = {f[0] - o[0], f[1] - o[1], f[2] - o[2]}, across = {x[0] - o[0], x[1] - o[1], x[2] - o[2]};
        double rim = Math.sqrt(1 - 0.09);
        // Turned a quarter about the first view's vertical: the loop is seen edge on, its ends across
        // it along that vertical.
        CameraMatrices side = CameraMatrices.fit(ball.bounds(),
                ViewPose.threeQuarter().turnedBy(org.teddyx.render.Arcball.axisAngle(0, 1, 0, Math.toRadians(90))), W, H, true);
        double v = MeshQuality.volume(ball);
        for (double height : new double[] {0.8, -0.6}) {
            // A half circle from one side of the rim to the other, standing 'height' along the facing direction.
            double[][] drawn = new double[2][31];
            for (int i = 0; i <= 30; i++) {
                double t = Math.PI * i / 30, a = -0.3 * Math.cos(t), h = rim + height * Math.sin(t);
                double[] p = new double[4];
                side.project(a * across[0] + h * facing[0], a * across[1] + h * facing[1], a * across[2] + h * facing[2], W, H, p);
                drawn[0][i] = p[0] - 0.5;
                drawn[1][i] = H - p[1] - 0.5;
            }
            FigureOperations.Applied applied = FigureOperations.extruded(ball, loop, cam, drawn, side, W, H);
            TriangleMesh m = applied.after();
            MeshChecker.assertWellFormed(m, "the ball after a silhouette " + height + " drawn side on");
            double reach = height > 0 ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
            for (int i = 0; i < m.vertexCount(); i++) {
                double along = m.x(i) * facing[0] + m.y(i) * facing[1] + m.z(i) * facing[2];
                // Near the part's axis, on the loop's side of the ball.
                if (along > 0 && Math.hypot(m.x(i) - along * facing[0], Math.hypot(m.y(i) - along * facing[1], m.z(i) - along * facing[2])) < 0.3) {
                    reach = height > 0 ? Math.max(reach, along) : Math.min(reach, along);
                }
            }
            if (height > 0) {
                assertEquals("extruded", applied.verb());
                assertTrue(MeshQuality.volume(m) > v, "a part adds volume");
                assertEquals(rim + height, reach, 0.05, "the part's tip as far out as drawn in the side view");
            } else {
                assertEquals("dug", applied.verb());
                assertTrue(MeshQuality.volume(m) < v, "a cavity takes volume away");
                assertEquals(rim + height, reach, 0.05, "the cavity's floor as deep as drawn in the side view (the ball's own surface "
                        + "on the axis is out at 1)");
            }
        }
    }

    @Test
    void aStrokeBesideTheFigure_isRefusedInOneLine_andTheFigureIsUntouched() {
        TriangleMesh ball = Shapes.icosphere(3, 1);
        CameraMatrices cam = camera(ball, true);
        double[] px = {0, W}, py = {2, 3};
        InvalidCutException e = assertThrows(InvalidCutException.class,
                () -> FigureOperations.apply(FigureOperations.Operation.CUT, ball, px, py, cam, W, H, false));
        assertTrue(!e.getMessage().contains("\n"), e.getMessage());
        IllegalArgumentException s = assertThrows(IllegalArgumentException.class,
                () -> FigureOperations.apply(FigureOperations.Operation.SMOOTH, ball, px, py, cam, W, H, false));
        assertTrue(s.getMessage().startsWith("the scribble does not pass over the figure"), s.getMessage());
    }

    @Test
    void aScribbleOverABumpySurface_smoothsOnlyWhereItPasses() {
        TriangleMesh ball = Shapes.icosphere(4, 1);
        double[] p = ball.positions().clone();
        java.util.Random random = new java.util.Random(7);
        for (int i = 0; i < p.length; i += 3) {
            double s = 1 + 0.03 * (random.nextDouble() - 0.5);
            p[i] *= s;
            p[i + 1] *= s;
            p[i + 2] *= s;
        }
        TriangleMesh bumpy = ball.withPositions(p);
        CameraMatrices cam = camera(bumpy, true);
        double[] c = new double[4];
        cam.project(0, 0, 0, W, H, c);
        double[] px = {c[0] - 80, c[0] + 80}, py = {H - c[1], H - c[1]};
        TriangleMesh smoothed = FigureOperations.apply(FigureOperations.Operation.SMOOTH, bumpy, px, py, cam, W, H, false).after();
        double radius = FigureOperations.smoothingRadius(bumpy);
        double[] q = smoothed.positions();
        double movedNear = 0, movedFar = 0;
        ViewFrame frame = ViewFrame.of(cam);
        double[][] line = frame.strokeInView(px, py, W, H);
        TriangleMesh seen = frame.toView(bumpy);
        for (int v = 0; v < bumpy.vertexCount(); v++) {
            double d = Math.hypot(q[3 * v] - p[3 * v], Math.hypot(q[3 * v + 1] - p[3 * v + 1], q[3 * v + 2] - p[3 * v + 2]));
            double sx = seen.x(v), sy = seen.y(v);
            double t = Math.max(0, Math.min(1, (sx - line[0][0]) / (line[0][1] - line[0][0])));
            double dist = Math.hypot(sx - (line[0][0] + t * (line[0][1] - line[0][0])), sy - line[1][0]);
            if (dist > radius * 1.01) {
                movedFar = Math.max(movedFar, d);
            } else if (dist < radius / 2) {
                movedNear = Math.max(movedNear, d);
            }
        }
        assertEquals(0, movedFar, 1e-12, "nothing outside the brush moves");
        assertTrue(movedNear > 1e-3, "the bumps under the scribble move: " + movedNear);
    }

    @Test
    void cutsAcrossTheTeddysHeadAndArms_keepTheSmallerPartsClosedAndUncrossed_sharpWhereARoundedRimWouldCross() {
        // Wavy strokes across the sample's head and arms in the three-quarter view, keeping the part
        // above: two pieces close together, whose rounded rims used to meet (faces crossing on 1-4
        // of these 21 strokes, as the figure changed).
        TriangleMesh teddy = org.teddyx.geometry.pipeline.TeddyPipeline.build(
                org.teddyx.testing.FigureStrokes.samples().get(1).stroke(), -1, true,
                org.teddyx.geometry.pipeline.FigureOptions.DEFAULT).mesh();
        int w = 700, h = 560;
        CameraMatrices cam = CameraMatrices.fit(teddy.bounds(), ViewPose.threeQuarter(), w, h, true);
        int refused = 0;
        for (int k = 0; k <= 20; k++) {
            double share = 0.25 + 0.0125 * k;
            double[] px = new double[41], py = new double[41];
            for (int i = 0; i <= 40; i++) {
                px[i] = (0.03 + 0.94 * i / 40) * w;
                py[i] = (share + 0.01 * Math.sin(i / 6.0)) * h;
            }
            FigureOperations.Applied cut;
            try {
                cut = FigureOperations.apply(FigureOperations.Operation.CUT, teddy, px, py, cam, w, h, true);
            } catch (InvalidCutException e) {
                refused++; // a rim touching itself at a point: refused in one line, the figure kept
                continue;
            }
            for (String problem : MeshChecker.problems(cut.after())) {
                assertTrue(!problem.contains("intersect"), "the stroke at " + share + ": " + problem);
            }
            assertTrue(cut.status().startsWith("Cut: kept the smaller part"), cut.status());
        }
        assertTrue(refused <= 3, refused + " of 21 refused");
    }
}
