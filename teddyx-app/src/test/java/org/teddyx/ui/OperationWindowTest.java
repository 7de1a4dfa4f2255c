package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.ui.WindowDriver.await;
import static org.teddyx.ui.WindowDriver.onEdt;

import java.awt.Point;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.CameraMatrices;
import org.teddyx.testing.Displays;
import org.teddyx.testing.MeshChecker;

/**
 * Teddy's operations in the window, driven with java.awt.Robot under X: a stroke drawn across
 * the figure in the Mesh Viewing Pane cuts it where it was drawn, a scribble smooths it, and
 * Undo and Redo step through both.
 */
class OperationWindowTest {
    private WindowDriver driver;
    private TeddyWindow window;
    private Path out;

    @BeforeEach
    void open(TestInfo info) throws Exception {
        Displays.require();
        out = WindowDriver.freshFolder(info);
        driver = new WindowDriver();
        window = WindowDriver.openOnSample(new StrokeToFigure());
        driver.focus(window);
    }

    @AfterEach
    void close() throws Exception {
        WindowDriver.close(window);
    }

    /** Chooses {@code key}'s operation and waits until the pane has drawn a frame in its orthographic view. */
    private CameraMatrices choose(int key) throws Exception {
        driver.focus(window);
        driver.ctrl(key, false);
        MeshViewPane viewer = window.viewer();
        await("the operation chosen", () -> viewer.takesOverlayStrokes());
        await("an orthographic frame", () -> viewer.lastCamera() != null && viewer.lastCamera().orthographic());
        long frames = viewer.framesDrawn();
        onEdt(() -> {
            viewer.repaint();
            return null;
        });
        await("a frame after the choice", () -> viewer.framesDrawn() > frames);
        return viewer.lastCamera();
    }

    /** Drags with the left button across the pane at the height {@code yShare} of it; Shift held at the end when asked. */
    private void across(double yShare, boolean shiftAtEnd) throws Exception {
        MeshViewPane viewer = window.viewer();
        int w = onEdt(viewer::getWidth), h = onEdt(viewer::getHeight);
        Point start = WindowDriver.onScreen(viewer, 0.03 * w, yShare * h);
        driver.robot.mouseMove(start.x, start.y);
        driver.robot.waitForIdle();
        driver.robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 40; i++) {
            // A gentle wave, so the stroke is a stroke and not a ruler's line.
            Point p = WindowDriver.onScreen(viewer, (0.03 + 0.94 * i / 40) * w, (yShare + 0.01 * Math.sin(i / 6.0)) * h);
            driver.robot.mouseMove(p.x, p.y);
            driver.robot.delay(6);
        }
        if (shiftAtEnd) {
            driver.robot.keyPress(KeyEvent.VK_SHIFT);
        }
        driver.robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        if (shiftAtEnd) {
            driver.robot.keyRelease(KeyEvent.VK_SHIFT);
        }
        driver.robot.waitForIdle();
    }

    /** The share of {@code m}'s vertices that {@code camera} shows below pane height {@code y} (AWT pixels, down). */
    private static double shareBelow(TriangleMesh m, CameraMatrices camera, int w, int h, double y) {
        double[] p = new double[4];
        int below = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            camera.project(m.x(v), m.y(v), m.z(v), w, h, p);
            if (h - p[1] > y) {
                below++;
            }
        }
        return (double) below / m.vertexCount();
    }

    @Test
    void aStrokeAcrossTheFigure_cutsItWhereItWasDrawn_keepsTheLargerPart_andUndoAndRedoStepThroughIt() throws Exception {
        TriangleMesh original = window.viewer().mesh();
        double volume = MeshQuality.volume(original);
        CameraMatrices camera = choose(KeyEvent.VK_K);
        int w = onEdt(window.viewer()::getWidth), h = onEdt(window.viewer()::getHeight);
        assertTrue(shareBelow(original, camera, w, h, 0.36 * h) < 0.95, "the sample reaches above the line to be drawn");

        across(0.36, false);
        await("the cut figure", () -> !window.operating() && window.shownFigure().source().startsWith("the cut figure"));
        TriangleMesh cut = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("cut.png").toFile());
        MeshChecker.assertWellFormed(cut, "the cut figure");
        double kept = MeshQuality.volume(cut) / volume;
        assertTrue(kept > 0.5 && kept < 0.99, "the larger part stays, smaller than the whole: " + kept);
        // Where it was drawn: seen through the camera the stroke was drawn over, the part lies below
        // the line (the wave and the rounded rim take up to 2 % of the pane).
        assertTrue(shareBelow(cut, camera, w, h, 0.36 * h - 0.02 * h) > 0.999, "the kept part lies below the stroke");
        assertEquals("the cut figure (from the sample figure)", window.shownFigure().source());
        long frames = window.viewer().framesDrawn();
        onEdt(() -> {
            window.viewer().repaint();
            return null;
        });
        await("a frame of the cut figure", () -> window.viewer().framesDrawn() > frames);
        assertArrayEquals(camera.modelView(), window.viewer().lastCamera().modelView(), 0, "the view does not jump at a cut");
        assertTrue(window.statusText().startsWith("Cut: kept the larger part"), window.statusText());
        assertTrue(window.figureInfo().startsWith("the cut figure (from the sample figure): "), window.figureInfo());

        driver.ctrl(KeyEvent.VK_Z, false);
        await("the figure before the cut", () -> window.viewer().mesh() == original);
        assertTrue(window.statusText().startsWith("Undid: the sample figure is back"), window.statusText());
        driver.ctrl(KeyEvent.VK_Z, true);
        await("the cut again", () -> window.viewer().mesh() == cut);
        assertTrue(window.statusText().startsWith("Redid: the cut figure"), window.statusText());
    }

    @Test
    void shiftAtTheStrokesEnd_keepsTheSmallerPart() throws Exception {
        TriangleMesh original = window.viewer().mesh();
        choose(KeyEvent.VK_K);
        across(0.36, true);
        await("the cut figure", () -> !window.operating() && window.shownFigure().source().startsWith("the cut figure"));
        TriangleMesh cut = window.viewer().mesh();
        // Above the line lie the head and an arm: the smaller side may be more than one piece, each a closed sphere.
        int pieces = 1, euler = 2;
        for (String problem : MeshChecker.problems(cut)) {
            java.util.regex.Matcher c = java.util.regex.Pattern.compile("(\\d+) connected components, not 1").matcher(problem);
            java.util.regex.Matcher e = java.util.regex.Pattern.compile("Euler characteristic .* = (-?\\d+), not 2").matcher(problem);
            if (c.matches()) {
                pieces = Integer.parseInt(c.group(1));
            } else if (e.matches()) {
                euler = Integer.parseInt(e.group(1));
            } else {
                throw new AssertionError("the smaller part is closed, manifold and outward: " + problem);
            }
        }
        assertEquals(2 * pieces, euler, "each piece of the smaller part is of genus 0");
        double kept = MeshQuality.volume(cut) / MeshQuality.volume(original);
        assertTrue(kept > 0.01 && kept < 0.5, "the smaller part: " + kept);
        assertTrue(window.statusText().startsWith("Cut: kept the smaller part"), window.statusText());
    }

    @Test
    void aScribbleSmoothsTheFigureUnderIt_keepsItsTrianglesAndVolume_andUndoBringsTheCreaseBack() throws Exception {
        TriangleMesh original = window.viewer().mesh();
        choose(KeyEvent.VK_B);
        across(0.5, false);
        await("the smoothed figure", () -> !window.operating() && window.shownFigure().source().startsWith("the smoothed figure"));
        TriangleMesh smoothed = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("smoothed.png").toFile());
        MeshChecker.assertWellFormed(smoothed, "the smoothed figure");
        assertArrayEquals(original.triangles(), smoothed.triangles(), "smoothing moves vertices, it keeps the triangles");
        assertNotEquals(original, smoothed, "the scribble moved the surface under it");
        assertEquals(1, MeshQuality.volume(smoothed) / MeshQuality.volume(original), 0.01, "Taubin's steps keep the volume");
        assertTrue(window.statusText().startsWith("Smoothed "), window.statusText());

        driver.ctrl(KeyEvent.VK_Z, false);
        await("the figure before the smoothing", () -> window.viewer().mesh() == original);

        // Turn the View gives the left button back to turning, in perspective.
        driver.ctrl(KeyEvent.VK_T, false);
        await("turning again", () -> !window.viewer().takesOverlayStrokes() && window.operation() == null);
        assertSame(original, window.viewer().mesh());
    }

    @Test
    void aStrokeDrawnBesideTheFiguresOwn_addsAPartWhereItWasDrawn_joinedIntoOneClosedFigure_andUndoTakesItAway() throws Exception {
        Sketchpad pad = window.sketchpad();
        TriangleMesh opening = window.viewer().mesh();
        driver.drag(pad, WindowDriver.ellipse(pad, 110, 80, 48));
        await("the figure of the stroke", () -> !window.building() && window.viewer().mesh() != opening
                && window.shownFigure().source().equals(TeddyWindow.FIGURE_OF_STROKE));
        TriangleMesh body = window.viewer().mesh();
        driver.focus(window);
        driver.ctrl(KeyEvent.VK_J, false);
        await("adding parts", () -> window.addingParts());

        // A head on the body's right: its circle reaches 70 pixels past the body's outline.
        int w = onEdt(pad::getWidth), h = onEdt(pad::getHeight);
        double[] head = new double[2 * 40];
        for (int i = 0; i < 40; i++) {
            double a = 2 * Math.PI * i / 40 * 0.97;
            head[2 * i] = Math.round(w / 2.0 + 130 + 50 * Math.cos(a));
            head[2 * i + 1] = Math.round(h / 2.0 + 50 * Math.sin(a));
        }
        driver.drag(pad, head);
        await("the joined figure", () -> !window.operating() && window.shownFigure().source().startsWith("the joined figure"));
        TriangleMesh joined = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("joined.png").toFile());
        MeshChecker.assertWellFormed(joined, "the body with its head");
        assertTrue(MeshQuality.volume(joined) > MeshQuality.volume(body), "the part adds volume");
        // The pad's x is the figure's x: the head reaches out to the right of the body, as drawn.
        double bodyRight = body.bounds()[3], joinedRight = joined.bounds()[3];
        assertTrue(joinedRight > bodyRight + 40, "the head reaches " + (joinedRight - bodyRight) + " past the body, drawn 70 past it");
        assertEquals(1, pad.partStrokes().size(), "the part's stroke stays on the pad");
        assertTrue(window.statusText().startsWith("Added a part in front"), window.statusText());

        driver.ctrl(KeyEvent.VK_Z, false);
        await("the body alone again", () -> window.viewer().mesh() == body);
        driver.ctrl(KeyEvent.VK_J, false);
        await("one stroke again", () -> !window.addingParts());
    }

    /** Left-drags through {@code xy} (pane pixels, x y pairs) over the Mesh Viewing Pane. */
    private void dragOverView(double[] xy) throws Exception {
        driver.drag(window.viewer(), xy);
    }

    /** Where the front of {@code m}'s bounding box's middle is on the view, in pixels from its top left. */
    private double[] frontCentre(CameraMatrices camera, TriangleMesh m) throws Exception {
        int w = onEdt(window.viewer()::getWidth), h = onEdt(window.viewer()::getHeight);
        double[] c = new double[4], b = m.bounds();
        camera.project((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, b[5], w, h, c);
        return new double[] {c[0], h - c[1]};
    }

    /** A loop of {@code n} whole-pixel points round (cx, cy), stopping just short of closing, as a hand draws it. */
    private static double[] loop(double cx, double cy, double r, int n) {
        double[] loop = new double[2 * n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n * 0.97;
            loop[2 * i] = Math.round(cx + r * Math.cos(a));
            loop[2 * i + 1] = Math.round(cy + r * Math.sin(a));
        }
        return loop;
    }

    @Test
    void aLoopOnTheFigureThenASilhouette_extrudeAPartTowardsTheViewer_asFarAsDrawn() throws Exception {
        driver.ctrl(KeyEvent.VK_0, true); // the front view: the figure as its stroke was drawn
        TriangleMesh original = window.viewer().mesh();
        CameraMatrices camera = choose(KeyEvent.VK_U);
        int h = onEdt(window.viewer()::getHeight);
        double[] centre = frontCentre(camera, original);
        double cx = centre[0], cy = centre[1], r = 18;
        dragOverView(loop(cx, cy, r, 36));
        await("the loop kept for its silhouette", () -> window.statusText().startsWith("Now the silhouette"));
        // From the loop's left, up 70 pixels to a rounded tip, down to its right: the part seen from the side.
        double[] arm = new double[2 * 31];
        for (int i = 0; i <= 30; i++) {
            double t = Math.PI * i / 30;
            arm[2 * i] = Math.round(cx - r * Math.cos(t));
            arm[2 * i + 1] = Math.round(cy - 70 * Math.sin(t) * Math.min(1, 3 * Math.sin(t)));
        }
        dragOverView(arm);
        await("the extruded figure", () -> !window.operating() && window.shownFigure().source().startsWith("the extruded figure"));
        TriangleMesh extruded = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("extruded.png").toFile());
        MeshChecker.assertWellFormed(extruded, "the extruded figure");
        assertTrue(MeshQuality.volume(extruded) > MeshQuality.volume(original), "the part adds volume");
        assertTrue(window.statusText().startsWith("Extruded a part"), window.statusText());
        // The base faces the viewer, so the part stands out towards it, about as far as the silhouette rose.
        org.teddyx.render.ViewFrame frame = org.teddyx.render.ViewFrame.of(camera);
        double reach = 70 / frame.pixelsPerUnit(h);
        double before = frame.toView(original).bounds()[5], after = frame.toView(extruded).bounds()[5];
        assertTrue(after - before > 0.3 * reach, "the part stands out " + (after - before) + " towards the viewer, drawn " + reach);
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the figure before the extrusion", () -> window.viewer().mesh() == original);
    }

    @Test
    void aLoopOnTheFigure_thenTheViewTurned_thenASilhouetteDrawnAsThePartSeenFromTheSide_extrudesItAsFarAsDrawn() throws Exception {
        driver.ctrl(KeyEvent.VK_0, true);
        TriangleMesh original = window.viewer().mesh();
        CameraMatrices camera = choose(KeyEvent.VK_U);
        int w = onEdt(window.viewer()::getWidth), h = onEdt(window.viewer()::getHeight);
        double[] centre = frontCentre(camera, original);
        double cx = centre[0], cy = centre[1], r = 18;
        dragOverView(loop(cx, cy, r, 36));
        await("the loop kept for its silhouette", () -> window.statusText().startsWith("Now the silhouette"));
        // Turn the figure aside with the right button, about the view's vertical, and wait for the turned frame.
        long frames = window.viewer().framesDrawn();
        double[] turn = new double[2 * 21];
        for (int i = 0; i <= 20; i++) {
            turn[2 * i] = Math.round(0.5 * w - 0.3 * w * i / 20);
            turn[2 * i + 1] = Math.round(0.5 * h);
        }
        driver.rightDrag(window.viewer(), turn);
        await("a turned frame", () -> window.viewer().framesDrawn() > frames);
        CameraMatrices side = window.viewer().lastCamera();
        ImageIO.write(driver.capture(window), "png", out.resolve("loop-turned.png").toFile());
        org.teddyx.render.ViewFrame front = org.teddyx.render.ViewFrame.of(camera);
        double[] facing = front.pointFromView(0, 0, 1), o = front.pointFromView(0, 0, 0);
        for (int q = 0; q < 3; q++) {
            facing[q] -= o[q];
        }
        org.teddyx.render.ViewFrame turned = org.teddyx.render.ViewFrame.of(side);
        double[] sight = turned.directionToView(facing[0], facing[1], facing[2]);
        assertTrue(Math.abs(sight[2]) < Math.cos(Math.toRadians(30)), "the view turned at least 30 degrees, its facing at " + sight[2]);
        // The part seen from the side: from the loop's top to its bottom (the view's vertical stays across the
        // loop as the view turns about it), standing 'rise' units out along the loop's facing direction.
        double unit = front.pixelsPerUnit(h), rise = 60 / unit, half = r / unit;
        double[] bottom = frontPoint(front, original, cx, cy + r), top = frontPoint(front, original, cx, cy - r);
        double[] arm = new double[2 * 31];
        for (int i = 0; i <= 30; i++) {
            double t = Math.PI * i / 30, s = 0.5 - 0.5 * Math.cos(t), up = rise * Math.sin(t) * Math.min(1, 3 * Math.sin(t));
            double[] p = new double[4];
            side.project(top[0] + s * (bottom[0] - top[0]) + up * facing[0], top[1] + s * (bottom[1] - top[1]) + up * facing[1],
                    top[2] + s * (bottom[2] - top[2]) + up * facing[2], w, h, p);
            arm[2 * i] = Math.round(p[0]);
            arm[2 * i + 1] = Math.round(h - p[1]);
        }
        dragOverView(arm);
        await("the extruded figure", () -> !window.operating() && window.shownFigure().source().startsWith("the extruded figure"));
        TriangleMesh extruded = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("extruded-turned.png").toFile());
        MeshChecker.assertWellFormed(extruded, "the figure extruded from a turned view");
        assertTrue(MeshQuality.volume(extruded) > MeshQuality.volume(original), "the part adds volume");
        assertTrue(window.statusText().startsWith("Extruded a part"), window.statusText());
        // Out along the loop's facing direction (the front view's viewer), as far as the silhouette rose in the turned view.
        double before = front.toView(original).bounds()[5], after = front.toView(extruded).bounds()[5];
        double baseDepth = frontDepthInView(front, original, cx, cy);
        assertEquals(rise, after - baseDepth, 0.25 * rise + half,
                "the part's tip " + (after - baseDepth) + " out of the base, drawn " + rise + " (the figure's front was " + (before - baseDepth) + ")");
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the figure before the extrusion", () -> window.viewer().mesh() == original);
    }

    /** The point of {@code m}'s front under pane pixel (px, py) of the front view, in the figure's frame. */
    private double[] frontPoint(org.teddyx.render.ViewFrame front, TriangleMesh m, double px, double py) throws Exception {
        int w = onEdt(window.viewer()::getWidth), h = onEdt(window.viewer()::getHeight);
        double[][] xy = front.strokeInView(new double[] {px}, new double[] {py}, w, h);
        double z = frontDepth(front.toView(m), xy[0][0], xy[1][0]);
        return front.pointFromView(xy[0][0], xy[1][0], z);
    }

    /** How far towards the front view's viewer {@code m}'s front lies under pane pixel (px, py). */
    private double frontDepthInView(org.teddyx.render.ViewFrame front, TriangleMesh m, double px, double py) throws Exception {
        int w = onEdt(window.viewer()::getWidth), h = onEdt(window.viewer()::getHeight);
        double[][] xy = front.strokeInView(new double[] {px}, new double[] {py}, w, h);
        return frontDepth(front.toView(m), xy[0][0], xy[1][0]);
    }

    /** The largest z of {@code seen}'s triangles over (x, y). */
    private static double frontDepth(TriangleMesh seen, double x, double y) {
        double best = Double.NEGATIVE_INFINITY;
        for (int t = 0; t < seen.triangleCount(); t++) {
            int a = seen.corner(t, 0), b = seen.corner(t, 1), c = seen.corner(t, 2);
            double d = (seen.x(b) - seen.x(a)) * (seen.y(c) - seen.y(a)) - (seen.x(c) - seen.x(a)) * (seen.y(b) - seen.y(a));
            double u = ((x - seen.x(a)) * (seen.y(c) - seen.y(a)) - (seen.x(c) - seen.x(a)) * (y - seen.y(a))) / d;
            double v = ((seen.x(b) - seen.x(a)) * (y - seen.y(a)) - (x - seen.x(a)) * (seen.y(b) - seen.y(a))) / d;
            if (d != 0 && u >= 0 && v >= 0 && u + v <= 1) {
                best = Math.max(best, seen.z(a) + u * (seen.z(b) - seen.z(a)) + v * (seen.z(c) - seen.z(a)));
            }
        }
        return best;
    }

    @Test
    void aLoopOnTheFigureThenASilhouetteKeptInsideIt_digsACavityIntoTheFigure_andUndoFillsItIn() throws Exception {
        driver.ctrl(KeyEvent.VK_0, true);
        TriangleMesh original = window.viewer().mesh();
        CameraMatrices camera = choose(KeyEvent.VK_U);
        int h = onEdt(window.viewer()::getHeight);
        double[] centre = frontCentre(camera, original);
        double cx = centre[0], cy = centre[1], r = 24;
        dragOverView(loop(cx, cy, r, 40));
        await("the loop kept for its silhouette", () -> window.statusText().startsWith("Now the silhouette"));
        // From the loop's left, 16 pixels down into it and back up to its right: the cavity seen from the side.
        double[] profile = new double[2 * 31];
        for (int i = 0; i <= 30; i++) {
            double t = Math.PI * i / 30;
            profile[2 * i] = Math.round(cx - r * Math.cos(t));
            profile[2 * i + 1] = Math.round(cy + 16 * Math.sin(t));
        }
        dragOverView(profile);
        await("the dug figure", () -> !window.operating() && window.shownFigure().source().startsWith("the dug figure"));
        TriangleMesh dug = window.viewer().mesh();
        ImageIO.write(driver.capture(window), "png", out.resolve("dug.png").toFile());
        MeshChecker.assertWellFormed(dug, "the dug figure");
        assertTrue(MeshQuality.volume(dug) < MeshQuality.volume(original), "the cavity takes volume away");
        assertTrue(window.statusText().startsWith("Dug a cavity"), window.statusText());
        // The base faces the viewer, so the cavity goes away from it: nothing new comes nearer the viewer.
        org.teddyx.render.ViewFrame frame = org.teddyx.render.ViewFrame.of(camera);
        assertTrue(frame.toView(dug).bounds()[5] <= frame.toView(original).bounds()[5] + 1e-6, "no part stands out");
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the figure before the digging", () -> window.viewer().mesh() == original);
    }
}
