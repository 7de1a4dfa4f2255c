package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.ui.WindowDriver.await;
import static org.teddyx.ui.WindowDriver.onEdt;

import java.awt.Component;
import java.awt.Container;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjModel;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.render.Arcball;
import org.teddyx.render.MeshRenderer;
import org.teddyx.render.ViewPose;
import org.teddyx.testing.Cursors;
import org.teddyx.testing.Displays;
import org.teddyx.testing.Silhouettes;

/**
 * The real TeddyX window under X (Xvfb in CI), driven with the mouse and the keyboard through
 * java.awt.Robot; what it shows is read back from the screen and checked against the geometry.
 */
class TeddyWindowTest {
    private static final String CUBE_WITH_FACE_NORMALS = String.join("\n",
            "# a unit cube, one normal per face", "o cube", "v 0 0 0", "v 1 0 0", "v 0 1 0", "v 1 1 0", "v 0 0 1", "v 1 0 1",
            "v 0 1 1", "v 1 1 1", "vn -1 0 0", "vn 1 0 0", "vn 0 -1 0", "vn 0 1 0", "vn 0 0 -1", "vn 0 0 1",
            "f 1//1 5//1 7//1 3//1", "f 2//2 4//2 8//2 6//2", "f 1//3 2//3 6//3 5//3",
            "f 3//4 7//4 8//4 4//4", "f 1//5 3//5 4//5 2//5", "f 5//6 6//6 8//6 7//6", "");

    private WindowDriver driver;
    private RecordingPipeline pipeline;
    private TeddyWindow window;
    private Path out;

    @BeforeEach
    void open(TestInfo info) throws Exception {
        Displays.require();
        out = WindowDriver.freshFolder(info);
        driver = new WindowDriver();
        pipeline = new RecordingPipeline(new StrokeToFigure());
        window = WindowDriver.openOnSample(pipeline);
        hover();
    }

    @AfterEach
    void close() throws Exception {
        WindowDriver.close(window);
    }

    /** Keys go to the focused window. */
    private void hover() throws Exception {
        driver.focus(window);
    }

    private double[] ellipse(double rx, double ry, int points) throws Exception {
        int w = onEdt(() -> window.sketchpad().getWidth()), h = onEdt(() -> window.sketchpad().getHeight());
        double[] xy = new double[2 * points];
        for (int i = 0; i < points; i++) {
            double a = 2 * Math.PI * i / points * 0.97;   // stop short of the start: the stroke closes itself
            xy[2 * i] = Math.round(w / 2.0 + rx * Math.cos(a));
            xy[2 * i + 1] = Math.round(h / 2.0 + ry * Math.sin(a));
        }
        return xy;
    }

    private void drawFigure(double[] xy) throws Exception {
        int before = pipeline.calls.size();
        driver.drag(window.sketchpad(), xy);
        await("the figure of the stroke", () -> pipeline.calls.size() > before && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
    }

    private void screenshot(String name) throws Exception {
        ImageIO.write(driver.capture(window), "png", out.resolve(name + ".png").toFile());
    }

    /** Whether the viewer's pixels on screen are the projection of {@code mesh} through the viewer's camera. */
    private double viewerIou(TriangleMesh mesh) throws Exception {
        long frames = window.viewer().framesDrawn();
        onEdt(() -> {
            window.viewer().repaint();
            return null;
        });
        await("a fresh frame", () -> window.viewer().framesDrawn() > frames);
        Thread.sleep(100);
        BufferedImage shot = driver.capture(window.viewer());
        int w = shot.getWidth(), h = shot.getHeight();
        boolean[] drawn = new boolean[w * h];
        int br = Math.round(MeshRenderer.BACKGROUND[0] * 255), bg = Math.round(MeshRenderer.BACKGROUND[1] * 255),
                bb = Math.round(MeshRenderer.BACKGROUND[2] * 255);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int rgb = shot.getRGB(x, y);
                boolean bgPixel = Math.abs((rgb >> 16 & 0xff) - br) <= 3 && Math.abs((rgb >> 8 & 0xff) - bg) <= 3
                        && Math.abs((rgb & 0xff) - bb) <= 3;
                drawn[(h - 1 - y) * w + x] = !bgPixel;   // bottom row first, as the oracle counts
            }
        }
        return Silhouettes.iou(drawn, Silhouettes.project(mesh, window.viewer().lastCamera(), w, h));
    }

    private void menu(String menuText, String itemText) throws Exception {
        JMenu m = onEdt(() -> {
            for (int i = 0; i < window.getJMenuBar().getMenuCount(); i++) {
                if (window.getJMenuBar().getMenu(i).getText().equals(menuText)) {
                    return window.getJMenuBar().getMenu(i);
                }
            }
            throw new AssertionError("no menu " + menuText);
        });
        driver.click(m);
        JMenuItem item = onEdt(() -> {
            for (Component c : m.getMenuComponents()) {
                if (c instanceof JMenuItem i && i.getText().equals(itemText)) {
                    return i;
                }
            }
            throw new AssertionError("no item " + itemText + " in " + menuText);
        });
        await(itemText + " showing", item::isShowing);
        driver.click(item);
    }

    @Test
    void aStrokeDrawnWithTheMouseBecomesTheFigureOnScreenPreviewsParametersAndExportsToObj() throws Exception {
        double[] drawn = ellipse(150, 80, 60);
        drawFigure(drawn);

        SketchedStroke s = window.sketchpad().stroke().orElseThrow();
        assertArrayEquals(new double[] {drawn[0], drawn[1]}, new double[] {s.x(0), s.y(0)}, "the stroke starts where pressed");
        assertTrue(s.pointCount() >= 30, "recorded " + s.pointCount() + " of 60 mouse positions");
        for (int i = 0; i < s.pointCount(); i++) {
            double best = Double.MAX_VALUE;
            for (int k = 0; k < drawn.length; k += 2) {
                best = Math.min(best, Math.hypot(s.x(i) - drawn[k], s.y(i) - drawn[k + 1]));
            }
            assertTrue(best <= 1, "recorded point " + i + " (" + s.x(i) + ", " + s.y(i) + ") is not where the mouse went");
        }
        assertEquals(StageOverlay.Stage.values().length, window.sketchpad().overlays().size(), "every stage of the pipeline is an overlay on the pad");
        double iou = viewerIou(window.viewer().mesh());
        assertTrue(iou > 0.95, "the viewer shows the stroke's figure: IoU " + iou);

        // Live preview: five clicks on the elevation spinner's up arrow.
        JButton up = onEdt(() -> WindowDriver.find(window.parameterPanel().elevationSpinner(), JButton.class).stream()
                .filter(b -> "Spinner.nextButton".equals(b.getName())).findFirst().orElseThrow());
        for (int i = 0; i < 5; i++) {
            driver.click(up);
            // Each click seen before the next: a press held past the spinner's auto-repeat delay
            // on a busy event thread would step it more than once.
            double expected = 1.0 + 0.1 * (i + 1);
            await("elevation " + expected, () -> Math.abs(window.parameterPanel().parameters().elevation() - expected) < 1e-9);
        }
        await("the preview at elevation 1.5", () -> !window.building() && pipeline.calls.get(pipeline.calls.size() - 1).elevation() == 1.5
                && window.viewer().mesh() == pipeline.lastFigure);
        assertEquals(1.5, window.parameterPanel().parameters().elevation(), 1e-12);

        Path obj = out.resolve("figure.obj");
        hover();
        menu("Triangulate", "Export to OBJ...");
        driver.chooseFile(obj);
        await("the export", () -> window.statusText().startsWith("Exported"));
        ObjModel written = ObjReader.read(obj);
        assertEquals(pipeline.lastFigure, written.mesh(), "the file holds the figure of the stroke");
        assertSame(pipeline.lastFigure, window.viewer().mesh(), "and the viewer shows it");
        List<String> lines = Files.readAllLines(obj);
        assertTrue(lines.contains("# elevation = 1.5"), lines.subList(0, 8).toString());
        assertTrue(lines.contains("# stroke points = " + s.pointCount()), lines.subList(0, 8).toString());
        iou = viewerIou(written.mesh());
        assertTrue(iou > 0.95, "after export the viewer shows the exported figure: IoU " + iou);
        screenshot("window-after-export");
    }

    /** A peanut: its waist is concave, so its approximate CDT needs Lawson's flips and differs from the exact one. */
    private double[] peanut(double rx, double ry, int points) throws Exception {
        int w = onEdt(() -> window.sketchpad().getWidth()), h = onEdt(() -> window.sketchpad().getHeight());
        double[] xy = new double[2 * points];
        for (int i = 0; i < points; i++) {
            double a = 2 * Math.PI * i / points * 0.97, waist = 1 - 0.7 * Math.sin(a) * Math.sin(a);
            xy[2 * i] = Math.round(w / 2.0 + rx * Math.cos(a));
            xy[2 * i + 1] = Math.round(h / 2.0 + ry * waist * Math.sin(a));
        }
        return xy;
    }

    /**
     * An oval whose end overshoots its start, the way a pen does: it runs outside the start and
     * back across it, leaving a tiny loop that the repair cuts off and the thesis rejects.
     */
    private double[] overshootingOval(double rx, double ry, int points) throws Exception {
        int w = onEdt(() -> window.sketchpad().getWidth()), h = onEdt(() -> window.sketchpad().getHeight());
        double over = 0.35;
        double[] xy = new double[2 * points];
        for (int i = 0; i < points; i++) {
            double a = (2 * Math.PI + over) * i / (points - 1);
            double past = a - (2 * Math.PI - over);
            double r = past <= 0 ? 1 : 1 + 0.12 * Math.sin(Math.PI * past / (2 * over)) - (past > over ? 0.24 * (past - over) / over : 0);
            xy[2 * i] = Math.round(w / 2.0 + r * rx * Math.cos(a));
            xy[2 * i + 1] = Math.round(h / 2.0 + r * ry * Math.sin(a));
        }
        return xy;
    }

    @Test
    void theTriangulationChoiceRebuildsTheFigureAndWithoutRepairASelfCrossingStrokeIsRefused() throws Exception {
        ParameterPanel panel = window.parameterPanel();
        JComboBox<?> method = onEdt(() -> (JComboBox<?>) named(panel, "triangulation"));
        JCheckBox repair = onEdt(() -> (JCheckBox) named(panel, "repair"));
        assertEquals(TriangulationMethod.EXACT, panel.parameters().method());
        assertTrue(panel.parameters().repair());

        drawFigure(peanut(170, 110, 72));
        SketchedStroke s = window.sketchpad().stroke().orElseThrow();
        TriangleMesh exact = window.viewer().mesh();
        StageOverlay exactCdt = padOverlay(StageOverlay.Stage.CDT);

        int calls = pipeline.calls.size();
        driver.choose(method, TriangulationMethod.THESIS);
        await("the figure of the approximate CDT", () -> pipeline.calls.size() > calls && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
        FigureParameters asked = pipeline.calls.get(pipeline.calls.size() - 1);
        assertEquals(TriangulationMethod.THESIS, asked.method());
        assertEquals(FigureParameters.defaults().withMethod(TriangulationMethod.THESIS), asked,
                "only the triangulation changed");
        FigureResult expected = new StrokeToFigure().build(s, asked);
        assertEquals(expected.mesh(), window.viewer().mesh(), "the viewer shows the figure of the approximate CDT");
        assertNotEquals(exact, window.viewer().mesh(), "which is not the exact CDT's figure");
        StageOverlay thesisCdt = padOverlay(StageOverlay.Stage.CDT);
        assertArrayEquals(expected.byStage().get(StageOverlay.Stage.CDT).triangles(), thesisCdt.triangles(), 0);
        assertFalse(Arrays.equals(exactCdt.triangles(), thesisCdt.triangles()), "the pad shows the approximate CDT");
        assertTrue(window.statusText().contains("thesis triangulation"), window.statusText());

        // Repair off: the stroke on the pad crosses nowhere and is built again; an overshooting one is refused.
        int before = pipeline.calls.size();
        driver.click(repair);
        await("the figure without repair", () -> pipeline.calls.size() > before && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
        assertFalse(pipeline.calls.get(pipeline.calls.size() - 1).repair());
        screenshot("panel-with-triangulation-and-repair");
        hover();
        driver.ctrl(KeyEvent.VK_N, false);
        await("the pad to clear", () -> window.sketchpad().stroke().isEmpty());
        TriangleMesh shown = window.viewer().mesh();
        double[] overshoot = overshootingOval(150, 100, 80);
        driver.drag(window.sketchpad(), overshoot);
        await("the stroke to be refused", () -> window.sketchpad().rejection() != null && !window.building());
        assertTrue(window.sketchpad().rejection().startsWith("it crosses itself"), window.sketchpad().rejection());
        // What to do first, then the pipeline's details (which segments meet where).
        assertTrue(window.statusText().startsWith("The stroke crosses itself where the red circle is: draw it again"),
                window.statusText());
        assertTrue(window.statusText().contains(" Invalid stroke: segment ") && window.statusText().contains(" meets segment "),
                window.statusText());
        assertSame(shown, window.viewer().mesh(), "a refused stroke leaves the figure on screen");
        screenshot("refused-without-repair");

        // Repair on again: the same pen stroke is repaired and becomes a figure.
        driver.click(repair);
        await("repair on", () -> panel.parameters().repair());
        hover();
        driver.ctrl(KeyEvent.VK_N, false);
        await("the pad to clear", () -> window.sketchpad().stroke().isEmpty());
        drawFigure(overshoot);
        assertNull(window.sketchpad().rejection());
        assertTrue(pipeline.calls.get(pipeline.calls.size() - 1).repair());
    }

    @Test
    void theInflationChoiceRaisesTheFigureByThePoissonEquationAndGreysOutTheChordalControls() throws Exception {
        ParameterPanel panel = window.parameterPanel();
        JComboBox<?> inflation = onEdt(() -> (JComboBox<?>) named(panel, "inflation"));
        Component roundness = onEdt(() -> named(panel, "roundness"));
        assertEquals(InflationKind.CHORDAL, panel.parameters().inflation());
        drawFigure(peanut(170, 110, 72));
        SketchedStroke s = window.sketchpad().stroke().orElseThrow();
        TriangleMesh chordal = window.viewer().mesh();
        assertTrue(onEdt(roundness::isEnabled));

        int calls = pipeline.calls.size();
        driver.choose(inflation, InflationKind.POISSON);
        await("the Poisson figure", () -> pipeline.calls.size() > calls && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
        FigureParameters asked = pipeline.calls.get(pipeline.calls.size() - 1);
        assertEquals(FigureParameters.defaults().withInflation(InflationKind.POISSON), asked, "only the inflation changed");
        assertEquals(new StrokeToFigure().build(s, asked).mesh(), window.viewer().mesh(), "the viewer shows the Poisson figure");
        assertNotEquals(chordal, window.viewer().mesh());
        assertFalse(onEdt(roundness::isEnabled), "roundness shapes the chordal inflation only");
        screenshot("panel-with-poisson-inflation");

        // Counted, as for the Poisson figure: the build starts after the preview's delay, so "not building" alone
        // can be seen before it starts, with the Poisson figure still on screen.
        int poissonCalls = pipeline.calls.size();
        driver.choose(inflation, InflationKind.CHORDAL);
        await("the chordal figure again", () -> panel.parameters().inflation() == InflationKind.CHORDAL
                && pipeline.calls.size() > poissonCalls && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
        assertEquals(chordal, window.viewer().mesh());
        assertTrue(onEdt(roundness::isEnabled));
    }

    private StageOverlay padOverlay(StageOverlay.Stage stage) throws Exception {
        return onEdt(() -> window.sketchpad().overlays().stream().filter(o -> o.stage() == stage).findFirst().orElseThrow());
    }

    private static Component named(Container root, String name) {
        return WindowDriver.find(root, Component.class).stream().filter(c -> name.equals(c.getName())).findFirst().orElseThrow();
    }

    @Test
    void anInvalidStrokeSaysWhyKeepsTheFigureAndThePadTakesTheNextStrokeButOnlyOne() throws Exception {
        TriangleMesh sample = window.viewer().mesh();
        int w = onEdt(() -> window.sketchpad().getWidth()), h = onEdt(() -> window.sketchpad().getHeight());
        // A bow tie: its second and fourth sides cross in the middle.
        double cx = w / 2.0, cy = h / 2.0;
        double[][] corners = {{cx - 120, cy - 90}, {cx + 120, cy + 90}, {cx + 120, cy - 90}, {cx - 120, cy + 90}, {cx - 120, cy - 60}};
        double[] bowTie = new double[2 * 4 * 20];
        int k = 0;
        for (int c = 0; c < 4; c++) {
            for (int i = 0; i < 20; i++) {
                double t = i / 20.0;
                bowTie[k++] = Math.round(corners[c][0] + t * (corners[c + 1][0] - corners[c][0]));
                bowTie[k++] = Math.round(corners[c][1] + t * (corners[c + 1][1] - corners[c][1]));
            }
        }
        driver.drag(window.sketchpad(), bowTie);
        await("the stroke to be rejected", () -> window.sketchpad().rejection() != null);
        assertTrue(window.sketchpad().rejection().startsWith("it crosses itself"), window.sketchpad().rejection());
        // What to do first, then the pipeline's details (which segments meet where).
        assertTrue(window.statusText().startsWith("The stroke crosses itself where the red circle is: draw it again"),
                window.statusText());
        assertTrue(window.statusText().contains(" Invalid stroke: segment ") && window.statusText().contains(" meets segment "),
                window.statusText());
        assertSame(sample, window.viewer().mesh(), "a rejected stroke leaves the figure on screen");
        screenshot("invalid-stroke");

        drawFigure(ellipse(120, 120, 48));
        assertNull(window.sketchpad().rejection());
        SketchedStroke kept = window.sketchpad().stroke().orElseThrow();

        int calls = pipeline.calls.size();
        driver.drag(window.sketchpad(), ellipse(60, 60, 24));
        await("the refusal", () -> window.statusText().startsWith("One stroke at a time"));
        assertEquals(kept, window.sketchpad().stroke().orElseThrow(), "the second stroke did not replace the first");
        assertEquals(calls, pipeline.calls.size());

        hover();
        driver.ctrl(KeyEvent.VK_N, false);
        await("the pad to clear", () -> window.sketchpad().stroke().isEmpty());
        drawFigure(ellipse(60, 100, 32));

        // View > Convex splits by its accelerator.
        boolean before = window.sketchpad().isOverlayVisible(StageOverlay.Stage.CONVEX_SPLITS);
        hover();
        driver.ctrl(KeyEvent.VK_2, false);
        await("the overlay toggle", () -> window.sketchpad().isOverlayVisible(StageOverlay.Stage.CONVEX_SPLITS) != before);
        assertEquals(!before, window.overlayItem(StageOverlay.Stage.CONVEX_SPLITS).isSelected());
    }

    @Test
    void aBadObjFileNeverReplacesTheFigureAndAGoodOneIsShownAndSavedWithItsOwnNormals() throws Exception {
        TriangleMesh sample = window.viewer().mesh();
        Path bad = out.resolve("bad.obj");
        Files.writeString(bad, "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n");
        driver.ctrl(KeyEvent.VK_O, false);
        driver.chooseFile(bad);
        String message = driver.dismissMessage();
        assertTrue(message.contains("bad.obj:2: vertex needs x y z"), message);
        assertTrue(window.statusText().contains("bad.obj:2:"), window.statusText());
        assertSame(sample, window.viewer().mesh(), "the bad file did not replace the figure");

        Path cube = out.resolve("cube.obj");
        Files.writeString(cube, CUBE_WITH_FACE_NORMALS);
        hover();
        driver.ctrl(KeyEvent.VK_O, false);
        driver.chooseFile(cube);
        await("the cube on screen", () -> window.viewer().mesh().triangleCount() == 12);
        ObjModel original = ObjReader.read(cube);
        assertEquals(original.mesh(), window.viewer().mesh());
        assertNotNull(window.shownFigure().cornerNormals(), "the file's normals are used");
        double iou = viewerIou(original.mesh());
        assertTrue(iou > 0.95, "the viewer shows the cube: IoU " + iou);
        screenshot("opened-cube");

        Path saved = out.resolve("saved.obj");
        hover();
        driver.ctrl(KeyEvent.VK_S, false);
        driver.chooseFile(saved);
        await("the save", () -> window.statusText().startsWith("Saved 12 triangles"));
        ObjModel back = ObjReader.read(saved);
        assertEquals(original.mesh(), back.mesh());
        assertArrayEquals(original.cornerNormals(), back.cornerNormals());
    }

    @Test
    void theViewerTurnsWithTheMouseZoomsWithTheWheelResetsAndShowsTheHapticCursorAndForce() throws Exception {
        MeshViewPane viewer = window.viewer();
        int w = onEdt(viewer::getWidth), h = onEdt(viewer::getHeight);
        // From the front (View > Front View), where "upright" is the screen's vertical.
        hover();
        driver.ctrl(KeyEvent.VK_0, true);
        await("the front view", () -> Arrays.equals(ViewPose.initial().rotation3(), viewer.pose().rotation3()));
        driver.drag(viewer, new double[] {w / 2.0, h / 2.0, w / 2.0 + 30, h / 2.0, w / 2.0 + 60, h / 2.0, w / 2.0 + 90, h / 2.0});
        double[] front = Arcball.apply(viewer.pose().rotation3(), new double[] {0, 0, 1});
        assertTrue(front[0] > 0.3, "dragging right turned the front of the figure right: " + front[0]);
        assertEquals(0, front[1], 0.02, "a horizontal drag keeps the figure upright");

        java.awt.Point centre = WindowDriver.onScreen(viewer, w / 2.0, h / 2.0);
        driver.robot.mouseMove(centre.x, centre.y);
        driver.robot.mouseWheel(-3);
        await("the zoom", () -> Math.abs(viewer.pose().zoom() - Math.pow(MeshViewPane.ZOOM_PER_NOTCH, 3)) < 1e-9);
        double iou = viewerIou(viewer.mesh());
        assertTrue(iou > 0.95, "zoomed view against the projection: IoU " + iou);

        hover();
        driver.ctrl(KeyEvent.VK_0, false);
        await("the reset", () -> viewer.pose().zoom() == 1);
        assertArrayEquals(ViewPose.threeQuarter().rotation3(), viewer.pose().rotation3(), 0, "Reset View: the three-quarter view");

        assertEquals("no haptic cursor", window.forceText());
        assertEquals(0, bluePixels(driver.capture(viewer)), "no cursor without a haptic view");
        window.setCursorSnapshot(Cursors.near(viewer.mesh(), 0.4, 0.3, 1.2, 0.12, 0, 4, 0, 8, true));
        await("the gauge", () -> window.forceText().equals("force 4.00 N of 8.0 N"));
        for (int tries = 0; bluePixels(driver.capture(viewer)) + greenPixels(driver.capture(viewer)) < 200; tries++) {
            assertTrue(tries < 100, "the haptic cursor never appeared in the viewer");
            Thread.sleep(50);
        }
        screenshot("haptic-cursor");
        window.setCursorSnapshot(null);
        await("the gauge", () -> window.forceText().equals("no haptic cursor"));
    }

    @Test
    void strokesAreSavedAndReopenedAndTheSketchpadIsSavedAsPng() throws Exception {
        drawFigure(ellipse(140, 100, 48));
        SketchedStroke drawn = window.sketchpad().stroke().orElseThrow();
        Path strokeFile = out.resolve("oval.stroke");
        hover();
        driver.ctrl(KeyEvent.VK_S, true);
        driver.chooseFile(strokeFile);
        await("the stroke save", () -> window.statusText().startsWith("Saved the stroke"));

        Path png = out.resolve("sketchpad.png");
        hover();
        driver.ctrl(KeyEvent.VK_P, false);
        driver.chooseFile(png);
        await("the PNG save", () -> window.statusText().startsWith("Saved the sketchpad"));
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals((int) onEdt(() -> window.sketchpad().getWidth()), img.getWidth());
        int dark = 0;
        for (int i = 0; i < drawn.pointCount(); i++) {
            int rgb = img.getRGB((int) drawn.x(i), (int) drawn.y(i));
            if ((rgb >> 16 & 0xff) < 120 && (rgb & 0xff) < 140) {
                dark++;
            }
        }
        assertTrue(dark > drawn.pointCount() / 2, "the stroke is in the PNG at its points: " + dark + " of " + drawn.pointCount());

        hover();
        driver.ctrl(KeyEvent.VK_N, false);
        await("the pad to clear", () -> window.sketchpad().stroke().isEmpty());
        int calls = pipeline.calls.size();
        driver.ctrl(KeyEvent.VK_O, true);
        driver.chooseFile(strokeFile);
        await("the reopened stroke's figure", () -> pipeline.calls.size() > calls && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
        assertEquals(drawn, window.sketchpad().stroke().orElseThrow());
        assertTrue(window.sketchpad().isLocked(), "an opened stroke is the pad's one stroke");
    }

    private static int bluePixels(BufferedImage img) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y), r = rgb >> 16 & 0xff, g = rgb >> 8 & 0xff, b = rgb & 0xff;
                if (b > r + 40 && b > g + 20) {
                    n++;
                }
            }
        }
        return n;
    }

    private static int greenPixels(BufferedImage img) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y), r = rgb >> 16 & 0xff, g = rgb >> 8 & 0xff, b = rgb & 0xff;
                if (g > r + 40 && g > b + 20) {
                    n++;
                }
            }
        }
        return n;
    }
}
