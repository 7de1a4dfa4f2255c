package org.teddyx.samples;

import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.TriangleMesh;

/**
 * The figure a first-time user sees when TeddyX opens with nothing given: the built-in teddy-bear
 * stroke through the whole pipeline with the default parameters (inflated, B-spline smoothed,
 * beautified).
 */
public final class SampleFigure {
    /** The sample stroke the window opens on. */
    public static final String SAMPLE = "teddy";

    private SampleFigure() {}

    /** The sample stroke, as drawn (sketchpad coordinates, y down). */
    public static Stroke stroke() {
        return Samples.stroke(SAMPLE);
    }

    /** The sample's figure with the product's defaults (beautified). */
    public static TriangleMesh mesh() {
        return mesh(FigureOptions.DEFAULT);
    }

    /** The sample's figure with {@code options}. */
    public static TriangleMesh mesh(FigureOptions options) {
        return TeddyPipeline.build(stroke(), -1, true, options).mesh();
    }
}
