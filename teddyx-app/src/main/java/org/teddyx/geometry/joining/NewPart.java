package org.teddyx.geometry.joining;

import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.mesh.TriangleMesh;

/**
 * The part a closed stroke drawn in a figure's own x-y plane makes: the pipeline's figure of it
 * with the default options ({@code TeddyPipeline.build}'s preparation, then its stages), lying
 * over the stroke. The pipeline reads a stroke in the
 * sketchpad's frame (y down) and turns its figure y up ({@code FlatFigures}), so the stroke goes
 * in with its y negated and the part comes out with its shadow on the stroke itself, centred on
 * z = 0 (not moved to the origin as an export would move it).
 */
public final class NewPart {
    private NewPart() {}

    /**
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
}
