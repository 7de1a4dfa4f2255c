package org.teddyx.geometry.stroke;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.Point2;

/**
 * Collects a stroke the way the sketchpad sees it: a press, drags, a release (thesis Section II:
 * "recording the xy-coordinates of mouse events ... when the user clicks the mouse, drags it, and
 * when they release the mouse button"). Not thread-safe; the sketchpad feeds it from the event
 * thread.
 */
public final class StrokeRecorder {
    private final List<Point2> points = new ArrayList<>();
    private boolean drawing;

    /** Starts a new stroke at the pressed point, discarding any unfinished one. */
    public void press(double x, double y) {
        points.clear();
        points.add(new Point2(x, y));
        drawing = true;
    }

    /** Adds a dragged point; ignored when no stroke is being drawn. */
    public void drag(double x, double y) {
        if (drawing) {
            points.add(new Point2(x, y));
        }
    }

    /**
     * Ends the stroke at the released point and returns the raw (unfiltered) loop.
     *
     * @throws IllegalStateException when no press started a stroke
     */
    public Stroke release(double x, double y) {
        if (!drawing) {
            throw new IllegalStateException("release without a press");
        }
        points.add(new Point2(x, y));
        drawing = false;
        return Stroke.of(points);
    }

    public boolean isDrawing() {
        return drawing;
    }

    /** The points so far, for drawing the stroke while it is made. */
    public List<Point2> points() {
        return List.copyOf(points);
    }
}
