package org.teddyx.samples;

import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.TriangleMesh;

/**
 * The figure a first-time user sees when TeddyX opens with nothing given: the built-in teddy-bear
 * stroke through the whole pipeline with the default parameters (inflated, B-spline smoothed,
 * refined on quadrics).
 */
public final class SampleFigure {
    /** The sample stroke the window opens on. */
    public static final String SAMPLE = "teddy";

    private SampleFigure() {}

    /** The sample stroke, as drawn (sketchpad coordinates, y down). */
    public static Stroke stroke() {
        return Samples.stroke(SAMPLE);
    }

    /** The sample's figure. */
    public static TriangleMesh mesh() {
        Stroke polygon = StrokePreparation.prepare(stroke(), -1, true);
        TriangleMesh inflated = Inflation.inflate(FlatFigures.ofValid(polygon, TriangulationMethod.EXACT),
                InflationOptions.DEFAULT).mesh();
        return QuadricRefiner.refine(inflated, RefineOptions.defaults());
    }
}
