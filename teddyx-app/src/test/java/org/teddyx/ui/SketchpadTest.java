package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.teddyx.ui.StageOverlay.Stage;

/** The pad driven by mouse events as Swing delivers them (no display needed). */
class SketchpadTest {
    private final List<SketchedStroke> finished = new ArrayList<>();
    private int refused;

    private Sketchpad pad() throws Exception {
        Sketchpad[] p = new Sketchpad[1];
        SwingUtilities.invokeAndWait(() -> {
            p[0] = new Sketchpad();
            p[0].setSize(300, 200);
            p[0].setStrokeListener(new Sketchpad.StrokeListener() {
                @Override
                public void strokeFinished(SketchedStroke s) {
                    finished.add(s);
                }

                @Override
                public void strokeRefused() {
                    refused++;
                }
            });
        });
        return p[0];
    }

    private static void mouse(Sketchpad pad, int id, int x, int y) throws Exception {
        SwingUtilities.invokeAndWait(() -> pad.dispatchEvent(new MouseEvent(pad, id, System.currentTimeMillis(),
                InputEvent.BUTTON1_DOWN_MASK, x, y, 1, false, MouseEvent.BUTTON1)));
    }

    /** Presses at the first point, drags through the rest and releases. */
    private static void draw(Sketchpad pad, int... xy) throws Exception {
        mouse(pad, MouseEvent.MOUSE_PRESSED, xy[0], xy[1]);
        for (int i = 2; i < xy.length; i += 2) {
            mouse(pad, MouseEvent.MOUSE_DRAGGED, xy[i], xy[i + 1]);
        }
        mouse(pad, MouseEvent.MOUSE_RELEASED, xy[xy.length - 2], xy[xy.length - 1]);
    }

    @Test
    void aStrokeIsRecordedInDrawingOrderWithRepeatedPixelsDropped() throws Exception {
        Sketchpad pad = pad();
        draw(pad, 50, 50, 150, 50, 150, 50, 150, 150, 50, 150);
        assertEquals(1, finished.size());
        assertArrayEquals(new double[] {50, 50, 150, 50, 150, 150, 50, 150}, finished.get(0).xy());
        assertEquals(finished.get(0), pad.stroke().orElseThrow());
        assertTrue(pad.isLocked());
    }

    @Test
    void onlyOneStrokeUntilTheSketchpadIsCleared() throws Exception {
        Sketchpad pad = pad();
        draw(pad, 50, 50, 150, 50, 150, 150);
        draw(pad, 10, 10, 20, 10, 20, 20);
        assertEquals(1, finished.size(), "the second stroke is refused");
        assertEquals(1, refused);
        assertEquals(3, pad.stroke().orElseThrow().pointCount());
        SwingUtilities.invokeAndWait(pad::clear);
        assertTrue(pad.stroke().isEmpty());
        draw(pad, 10, 10, 20, 10, 20, 20);
        assertEquals(2, finished.size());
    }

    @Test
    void aRejectedStrokeShowsWhyAndThePadTakesANewOne() throws Exception {
        Sketchpad pad = pad();
        draw(pad, 50, 50, 150, 150, 150, 50, 50, 150);
        SwingUtilities.invokeAndWait(() -> pad.rejectStroke("it crosses itself at segments 0 and 2", new double[] {100, 100}));
        assertFalse(pad.isLocked());
        BufferedImage img = pad.toImage();
        assertTrue(countNear(img, new Color(200, 30, 30), 0, 0, 300, 200) > 100, "the stroke and the banner are red");
        draw(pad, 20, 20, 80, 20, 80, 80);
        assertEquals(2, finished.size());
        assertNull(pad.rejection(), "a new stroke clears the old reason");
    }

    @Test
    void aClickWithoutADragIsAnInvalidStrokeWithoutBotheringThePipeline() throws Exception {
        Sketchpad pad = pad();
        draw(pad, 40, 40, 41, 40);
        assertTrue(finished.isEmpty());
        assertTrue(pad.rejection().contains("at least 3"), pad.rejection());
        assertFalse(pad.isLocked());
    }

    @Test
    void overlaysAreDrawnOnlyWhileSwitchedOn() throws Exception {
        Sketchpad pad = pad();
        draw(pad, 50, 50, 250, 50, 250, 150, 50, 150);
        // The chordal axis across the middle of the rectangle.
        StageOverlay axis = StageOverlay.ofSegments(Stage.CHORDAL_AXIS, new double[] {80, 100, 220, 100});
        SwingUtilities.invokeAndWait(() -> pad.showOverlays(List.of(axis)));
        Color c = Sketchpad.stageColour(Stage.CHORDAL_AXIS);
        assertTrue(pad.isOverlayVisible(Stage.CHORDAL_AXIS));
        assertTrue(countNear(pad.toImage(), c, 80, 95, 220, 105) > 200, "axis drawn where it lies");
        SwingUtilities.invokeAndWait(() -> pad.setOverlayVisible(Stage.CHORDAL_AXIS, false));
        assertEquals(0, countNear(pad.toImage(), c, 0, 0, 300, 200), "axis hidden");
        SwingUtilities.invokeAndWait(() -> pad.setOverlayVisible(Stage.CHORDAL_AXIS, true));
        assertTrue(countNear(pad.toImage(), c, 80, 95, 220, 105) > 200);
    }

    private static int countNear(BufferedImage img, Color c, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < Math.min(y1, img.getHeight()); y++) {
            for (int x = x0; x < Math.min(x1, img.getWidth()); x++) {
                Color p = new Color(img.getRGB(x, y));
                if (Math.abs(p.getRed() - c.getRed()) < 12 && Math.abs(p.getGreen() - c.getGreen()) < 12
                        && Math.abs(p.getBlue() - c.getBlue()) < 12) {
                    n++;
                }
            }
        }
        return n;
    }
}
