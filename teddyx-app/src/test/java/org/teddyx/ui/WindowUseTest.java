package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.ui.WindowDriver.await;
import static org.teddyx.ui.WindowDriver.onEdt;

import java.awt.Point;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JButton;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.teddyx.feel.DeviceKind;
import org.teddyx.feel.DevicePreference;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.ViewPose;
import org.teddyx.testing.Displays;

/**
 * The window as a new user meets it, under X with java.awt.Robot: sculpted work is never
 * replaced without asking and Undo brings it back, the sculpting tool's outline follows the
 * pointer, and what the window says of the figure, the parameters and the device is true.
 */
class WindowUseTest {
    private static final String CUBE = String.join("\n", "v 0 0 0", "v 1 0 0", "v 0 1 0", "v 1 1 0", "v 0 0 1", "v 1 0 1",
            "v 0 1 1", "v 1 1 1", "f 1 5 7 3", "f 2 4 8 6", "f 1 2 6 5", "f 3 7 8 4", "f 1 3 4 2", "f 5 6 8 7", "");

    private WindowDriver driver;
    private RecordingPipeline pipeline;
    private TeddyWindow window;
    private DevicePreference preference;
    private Path out;

    @BeforeEach
    void open(TestInfo info) throws Exception {
        Displays.require();
        out = WindowDriver.freshFolder(info);
        preference = new DevicePreference(out.resolve("device.properties"));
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

    private void drawFigure(double rx, double ry) throws Exception {
        int before = pipeline.calls.size();
        driver.drag(window.sketchpad(), WindowDriver.ellipse(window.sketchpad(), rx, ry, 48));
        await("the figure of the stroke", () -> pipeline.calls.size() > before && !window.building()
                && window.viewer().mesh() == pipeline.lastFigure);
    }

    private JButton elevationUp() throws Exception {
        return onEdt(() -> WindowDriver.find(window.parameterPanel().elevationSpinner(), JButton.class).stream()
                .filter(b -> "Spinner.nextButton".equals(b.getName())).findFirst().orElseThrow());
    }

    /**
     * One step up of the elevation spinner from the keyboard: a mouse press on its arrow held past
     * the auto-repeat delay on a busy event thread steps it twice.
     */
    private void elevationStepUp() throws Exception {
        javax.swing.JFormattedTextField field = onEdt(() -> ((javax.swing.JSpinner.DefaultEditor)
                window.parameterPanel().elevationSpinner().getEditor()).getTextField());
        driver.click(field);
        await("the elevation field to have the keyboard focus", field::isFocusOwner);
        driver.key(KeyEvent.VK_UP);
    }

    /** Ctrl+M, then a left-drag across the middle of the figure: carved until the sculpture says it changed. */
    private TriangleMesh carve() throws Exception {
        hover();
        driver.ctrl(KeyEvent.VK_M, false);
        await("sculpting", () -> window.sculpting().active() && window.viewer().isLive());
        MeshViewPane viewer = window.viewer();
        int w = onEdt(viewer::getWidth), h = onEdt(viewer::getHeight);
        for (int stroke = 0; !WindowDriver.<Boolean>onEdt(() -> window.sculpting().edited()); stroke++) {
            assertTrue(stroke < 10, "ten strokes across the figure never carved it");
            double[] path = new double[40];
            for (int i = 0; i < 20; i++) {
                path[2 * i] = w / 2.0 - 40 + 4 * i;
                path[2 * i + 1] = h / 2.0 + 3 * stroke;
            }
            driver.drag(viewer, path);
        }
        // The stroke's last mouse events and the worker's last steps may still be on their way when
        // the first step shows: the sculpture is taken once two snapshots, the input drained between
        // them, agree.
        TriangleMesh settled = window.sculpting().figure().get();
        for (int round = 0; ; round++) {
            assertTrue(round < 100, "the sculpture kept changing after the strokes ended");
            driver.robot.waitForIdle();
            onEdt(() -> null);
            TriangleMesh again = window.sculpting().figure().get();
            if (again.equals(settled)) {
                return again;
            }
            settled = again;
        }
    }

    private static int outlinePixels(BufferedImage img) {
        int n = 0, target = MeshViewPane.TOOL_OUTLINE.getRGB() & 0xffffff;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y) & 0xffffff;
                int dr = Math.abs((rgb >> 16) - (target >> 16)), dg = Math.abs((rgb >> 8 & 0xff) - (target >> 8 & 0xff)),
                        db = Math.abs((rgb & 0xff) - (target & 0xff));
                if (dr + dg + db < 60) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void aParameterChangeAfterCarving_asksFirst_keepsTheSculptureOnNo_andUndoBringsItBackAfterYes() throws Exception {
        drawFigure(150, 90);
        TriangleMesh original = window.viewer().mesh();
        FigureParameters before = window.parameterPanel().parameters();

        // The tool's outline follows the pointer in sculpt mode, and grows with Larger Tool.
        hover();
        driver.ctrl(KeyEvent.VK_M, false);
        await("sculpting", () -> window.sculpting().active() && window.viewer().isLive());
        assertTrue(window.figureInfo().startsWith("sculpting the figure of the stroke"), window.figureInfo());
        MeshViewPane viewer = window.viewer();
        int w = onEdt(viewer::getWidth), h = onEdt(viewer::getHeight);
        Point centre = WindowDriver.onScreen(viewer, w / 2.0, h / 2.0);
        // The outline is sized by the camera of the sculpture's own frames: move over the pane until two are drawn.
        long frames = viewer.framesDrawn();
        for (int i = 0; viewer.framesDrawn() < frames + 2; i++) {
            assertTrue(i < 400, "the pane drew no frames as the pointer moved over it");
            driver.robot.mouseMove(centre.x + i % 2, centre.y);
            Thread.sleep(25);
        }
        await("the tool's outline under the pointer", () -> viewer.toolOutline() != null);
        // The outline's size on screen, per pixel of the pane's height (the camera's vertical field of view is fixed).
        double small = WindowDriver.<Double>onEdt(() -> viewer.toolOutline()[2] / viewer.getHeight());
        int smallPixels = 0;
        for (int tries = 0; (smallPixels = outlinePixels(driver.capture(viewer))) < 30; tries++) {
            assertTrue(tries < 100, "the outline never showed: " + smallPixels + " pixels");
            Thread.sleep(50);
        }
        ImageIO.write(driver.capture(window), "png", out.resolve("sculpting-tool-outline.png").toFile());
        assertTrue(small * h > 3, "the outline is a circle you see: radius " + small * h + " px");
        driver.ctrl(KeyEvent.VK_CLOSE_BRACKET, false);
        await("a larger outline", () -> viewer.toolOutline() != null && viewer.toolOutline()[2] / viewer.getHeight() > small * 1.2);
        assertEquals(SculptController.STEP, WindowDriver.<Double>onEdt(() -> viewer.toolOutline()[2] / viewer.getHeight()) / small, 1e-6,
                "Larger Tool: one step larger");
        driver.ctrl(KeyEvent.VK_OPEN_BRACKET, false);
        await("the outline back", () -> Math.abs(viewer.toolOutline()[2] / viewer.getHeight() - small) < 1e-9);
        driver.ctrl(KeyEvent.VK_M, false);
        await("sculpting ended", () -> !window.sculpting().active() && !window.viewer().isLive());
        await("no outline once sculpting ends", () -> viewer.toolOutline() == null);

        TriangleMesh sculpted = carve();
        assertNotEquals(original, sculpted, "the carving changed the figure");

        // One click on the elevation spinner: the window asks; keeping the sculpture changes nothing.
        int builds = pipeline.calls.size();
        elevationStepUp();
        String question = driver.answer("Keep the Sculpture");
        assertTrue(question.startsWith("The sculpted figure is not saved. Replace it with the figure of the stroke with elevation 1.1"),
                question);
        await("the answer taken", () -> window.statusText().startsWith("Kept the sculpted figure"));
        assertTrue(window.sculpting().active() && window.viewer().isLive(), "still sculpting");
        assertEquals(before, window.parameterPanel().parameters(), "the parameters are back to the sculpture's");
        assertEquals(builds + 1, pipeline.calls.size());
        assertEquals(sculpted, window.sculpting().figure().get(), "the sculpture is as it was");

        // Again, and this time replace it: the new figure, not sculpting; then Undo brings the sculpture back.
        elevationStepUp();
        driver.answer("Replace");
        await("the new figure", () -> !window.building() && window.viewer().mesh() == pipeline.lastFigure
                && !window.viewer().isLive() && !window.sculpting().active());
        assertEquals(1.1, window.parameterPanel().parameters().elevation(), 0);
        assertFalse(window.sculptItem().isSelected());
        hover();
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the sculpture back", () -> window.shownFigure().source().startsWith("the sculpted figure"));
        assertEquals(sculpted, window.viewer().mesh(), "Undo reached back across the replacement");
        assertTrue(window.statusText().startsWith("Undid: the sculpted figure (from the figure of the stroke) is back"), window.statusText());
        assertTrue(window.figureInfo().startsWith("the sculpted figure (from the figure of the stroke): "), window.figureInfo());
        // And Redo brings the figure that replaced it back, without a question: nothing is lost either way.
        TriangleMesh replacement = pipeline.lastFigure;
        driver.ctrl(KeyEvent.VK_Z, true);
        await("the replacement back", () -> window.viewer().mesh() == replacement);
        assertTrue(window.statusText().startsWith("Redid: the figure of the stroke is back"), window.statusText());
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the sculpture back again", () -> sculpted.equals(window.viewer().mesh()));
    }

    @Test
    void openingAMeshOverASculpture_asksFirst_andUndoBringsTheSculptureBack() throws Exception {
        Path cube = Files.writeString(out.resolve("cube.obj"), CUBE);
        drawFigure(120, 120);
        TriangleMesh sculpted = carve();
        hover();
        driver.ctrl(KeyEvent.VK_O, false);
        driver.chooseFile(cube);
        String question = driver.answer("Replace");
        assertTrue(question.contains("Replace it with cube.obj?"), question);
        await("the cube on screen", () -> window.viewer().mesh().triangleCount() == 12 && !window.sculpting().active());
        assertTrue(window.figureInfo().startsWith("cube.obj: 8 vertices, 12 triangles"), window.figureInfo());
        hover();
        driver.ctrl(KeyEvent.VK_Z, false);
        await("the sculpture back", () -> sculpted.equals(window.viewer().mesh()));

        // Saved, it is no longer at stake: the next replacement does not ask.
        Path saved = out.resolve("sculpted.obj");
        hover();
        driver.ctrl(KeyEvent.VK_S, false);
        driver.chooseFile(saved);
        await("the save", () -> window.statusText().startsWith("Saved "));
        hover();
        driver.ctrl(KeyEvent.VK_O, false);
        driver.chooseFile(cube);
        await("the cube on screen without a question", () -> window.viewer().mesh().triangleCount() == 12);
    }

    @Test
    void whatTheWindowSaysOfTheFigureTheParametersAndTheStrokeIsTrue() throws Exception {
        assertArrayEquals(ViewPose.threeQuarter().rotation3(), window.viewer().pose().rotation3(), 0,
                "the window opens on the three-quarter view, where the figure's inflation shows");
        drawFigure(150, 90);
        assertTrue(window.figureInfo().startsWith("the figure of the stroke: "), window.figureInfo());

        // The elevation as it is written, after four clicks of 0.1 from 1.
        JButton up = elevationUp();
        for (int i = 1; i <= 4; i++) {
            driver.click(up);
            double expected = 1 + 0.1 * i;
            await("elevation " + expected, () -> Math.abs(window.parameterPanel().parameters().elevation() - expected) < 1e-9);
        }
        await("the preview at 1.4", () -> !window.building() && pipeline.calls.get(pipeline.calls.size() - 1).elevation() == 1.4
                && window.viewer().mesh() == pipeline.lastFigure);
        assertEquals(1.4, window.parameterPanel().parameters().elevation(), 0, "the value shown, not 1.4000000000000001");
        assertTrue(window.statusText().contains("(elevation 1.4, roundness 4)"), window.statusText());

        // The pad cleared: the figure on screen is no longer "the figure of the stroke".
        hover();
        driver.ctrl(KeyEvent.VK_N, false);
        await("the pad to clear", () -> window.sketchpad().stroke().isEmpty());
        assertTrue(window.figureInfo().startsWith("the figure of the cleared stroke: "), window.figureInfo());

        // A bow tie: the refusal leads with what to do, the details after; the whole message is on screen.
        int w = onEdt(() -> window.sketchpad().getWidth()), h = onEdt(() -> window.sketchpad().getHeight());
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
        await("the refusal", () -> window.sketchpad().rejection() != null && window.statusBar().isError());
        String said = window.statusText();
        assertTrue(said.startsWith("The stroke crosses itself where the red circle is: draw it again without crossing."), said);
        assertTrue(said.indexOf("segment") > said.indexOf("draw it again"), "segment numbers come after: " + said);
        assertTrue(window.figureInfo().startsWith("the figure of the cleared stroke: "), window.figureInfo());
        javax.swing.JTextArea area = window.statusBar().messageArea();
        await("the status laid out", () -> area.getHeight() >= area.getPreferredSize().height);
        assertEquals(said, onEdt(area::getText), "the whole message, not cut short");
        assertTrue(onEdt(area::getHeight) >= 2 * onEdt(() -> area.getFontMetrics(area.getFont()).getHeight()),
                "a long message takes the lines it needs at the default window size");
        ImageIO.write(driver.capture(window), "png", out.resolve("refused-stroke.png").toFile());
    }

    @Test
    void atTheDefaultSize_aFiguresStatusTakesAtMostTwoLines_andTheParametersFitInTwoRows() throws Exception {
        drawFigure(150, 110);
        String said = window.statusText();
        assertTrue(said.startsWith("Figure of ") && said.contains("dihedral"), said);
        javax.swing.JTextArea area = window.statusBar().messageArea();
        await("the status laid out", () -> area.getHeight() >= area.getPreferredSize().height);
        int lines = onEdt(() -> {
            int lineHeight = area.getFontMetrics(area.getFont()).getHeight();
            java.awt.geom.Rectangle2D first = area.modelToView2D(0), last = area.modelToView2D(area.getText().length());
            return 1 + (int) Math.round((last.getY() - first.getY()) / lineHeight);
        });
        assertTrue(lines <= 2, "the figure's status in " + lines + " lines: " + said);
        // The figure label on the right is whole: its preferred width is what it was given.
        javax.swing.JLabel figure = onEdt(() -> WindowDriver.find(window.statusBar(), javax.swing.JLabel.class).get(0));
        assertTrue(onEdt(figure::getWidth) >= onEdt(() -> figure.getPreferredSize().width), window.figureInfo());
        // The parameter panel is not squeezed: every control has at least its preferred width.
        javax.swing.JPanel panel = window.parameterPanel();
        assertTrue(onEdt(panel::getWidth) >= onEdt(() -> panel.getPreferredSize().width), "the parameter panel fits");
        ImageIO.write(driver.capture(window), "png", out.resolve("default-size.png").toFile());
    }

    @Test
    void choosingNoDevice_saysSo_andIsRememberedForTheNextStart() throws Exception {
        onEdt(() -> {
            window.enableDevices(preference, DeviceKind.MOUSE);
            return null;
        });
        await("the mouse session", () -> window.devices().session() != null && window.statusText().startsWith("Feeling the figure with the Mouse"));
        driver.menu(window, "Device", "None");
        await("no device", () -> window.devices().session() == null && window.statusText().startsWith("No haptic device"));
        assertTrue(preference.choseNone(), "None is remembered");
        assertEquals(java.util.Optional.empty(), preference.load());
    }
}
