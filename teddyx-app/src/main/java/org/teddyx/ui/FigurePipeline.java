package org.teddyx.ui;

/**
 * Stroke in, figure out: the 2D pipeline (polygon, convex splits, constrained Delaunay
 * triangulation, chordal axis, pruning; thesis Section III) followed by the inflation into a
 * closed mesh. The window calls it on a worker thread, never on the Event Dispatch Thread, and
 * calls it again whenever a parameter changes, so an implementation must be safe to call from
 * any one thread at a time and must not touch Swing.
 */
public interface FigurePipeline {
    /**
     * Builds the overlays and the figure for {@code stroke}.
     *
     * @throws InvalidStrokeException the stroke cannot be a figure's outline; the message says why
     */
    FigureResult build(SketchedStroke stroke, FigureParameters parameters) throws InvalidStrokeException;
}
