package org.teddyx.geometry.joining;

import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.mesh.TriangleMesh;

/**
 * The part a closed stroke makes: the pipeline's figure of it with the default options
 * ({@code TeddyPipeline.build}'s preparation, then its stages), lying over the stroke in the
 * figure's own x-y plane, centred on z = 0 (not moved to the origin as an export would move it).
 * The pipeline reads a stroke in the sketchpad's frame (y down) and turns its figure y up (in the
 * flat figure), so a stroke drawn on the pad ({@link #ofSketch}) goes in as it is, and a stroke
 * given in the figure's plane ({@link #of}, the {@code add} command's file) goes in mirrored.
 */
public final class NewPart {
    private NewPart() {}

    /**
     * The part of a stroke given in the figure's x-y plane (y up).
     *
     * @param minDistance the stroke filter's spacing (negative: the default, 0: the points as given)
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException when the stroke is not a usable closed stroke
     */
    public static TriangleMesh of(Stroke inFigurePlane, double minDistance) {
        // Prepared where it was drawn, so that an error quotes the file's own coordinates; the
        // filter, the repair and the validation are the same for a mirrored stroke.
        Stroke polygon = StrokePreparation.prepare(inFigurePlane, minDistance, true);
        int n = polygon.size();
        double[] ys = polygon.ys();
        int[] lines = new int[n];
        for (int i = 0; i < n; i++) {
            ys[i] = -ys[i];
            lines[i] = polygon.line(i);
        }
        return TeddyPipeline.ofPolygon(Stroke.of(polygon.xs(), ys, lines), FigureOptions.DEFAULT).mesh();
    }

    /**
     * The part of a stroke drawn on the sketchpad as the figure's own stroke was (y down): where
     * the pipeline puts that stroke's figure, which is where the figure's plane has it.
     *
     * @param minDistance the stroke filter's spacing (negative: the default, 0: the points as given)
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException when the stroke is not a usable closed stroke
     */
    public static TriangleMesh ofSketch(Stroke sketched, double minDistance) {
        return TeddyPipeline.build(sketched, minDistance, true, FigureOptions.DEFAULT).mesh();
    }
}
