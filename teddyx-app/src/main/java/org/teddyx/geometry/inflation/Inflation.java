package org.teddyx.geometry.inflation;

import java.util.List;
import org.teddyx.geometry.smoothing.AxisCurve;
import org.teddyx.geometry.smoothing.AxisCurves;
import org.teddyx.geometry.smoothing.BSplineSmoothing;
import org.teddyx.geometry.smoothing.HumpRoughness;
import org.teddyx.mesh.TriangleMesh;

/**
 * From the flat figure to the closed 3D figure (thesis Section II): elevate the chordal points,
 * smooth the raised axis curve by curve with B-splines, then build the mesh of arcs and strips.
 */
public final class Inflation {
    private Inflation() {}

    /** Inflates {@code figure} with {@code options}. */
    public static InflatedFigure inflate(PlanarFigure figure, InflationOptions options) {
        double[] spine = raise(figure, options);
        List<AxisCurve> curves = curves(figure);
        int kept = 0;
        if (options.smoothing() == Smoothing.BSPLINE && options.iterations() > 0) {
            spine = BSplineSmoothing.smooth(curves, spine, options.iterations());
            kept = FoldGuard.unfold(figure, spine);
        }
        TriangleMesh mesh = MeshConstruction.build(figure, spine, options.roundness());
        return new InflatedFigure(mesh, spine, curves, HumpRoughness.of(curves, spine), HumpRoughness.ofSleeves(curves, spine), kept);
    }

    /** x, y and height of every point of {@code figure}, before any smoothing. */
    public static double[] raise(PlanarFigure figure, InflationOptions options) {
        double[] h = Elevation.heights(figure, options.mode(), options.elevation());
        double[] spine = new double[3 * figure.pointCount()];
        for (int p = 0; p < figure.pointCount(); p++) {
            spine[3 * p] = figure.x(p);
            spine[3 * p + 1] = figure.y(p);
            spine[3 * p + 2] = h[p];
        }
        return spine;
    }

    /** The curves of the figure's chordal axis, split at its junction and terminal points. */
    public static List<AxisCurve> curves(PlanarFigure figure) {
        return AxisCurves.split(figure.pointCount(), figure.axisEdges(), new int[0]);
    }
}
