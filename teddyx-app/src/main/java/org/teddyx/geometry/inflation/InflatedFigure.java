package org.teddyx.geometry.inflation;

import java.util.List;
import org.teddyx.geometry.smoothing.AxisCurve;
import org.teddyx.mesh.TriangleMesh;

/**
 * What the inflation made: the closed mesh, the raised chordal axis it was built on (x, y and
 * height of every point of the flat figure, boundary points at height 0), the axis curves, and
 * the roughness of the heights along them, over the whole axis and along the sleeves only
 * ({@link org.teddyx.geometry.smoothing.HumpRoughness}), and how many chordal points the
 * smoothing had to leave where they were in the plane so that no flat triangle turned over.
 */
public record InflatedFigure(TriangleMesh mesh, double[] spine, List<AxisCurve> curves, double roughness,
        double sleeveRoughness, int pointsKeptInPlane) {
    public InflatedFigure {
        spine = spine.clone();
        curves = List.copyOf(curves);
    }

    /**
     * A figure raised without a chordal axis (the Poisson inflation): no spine, no axis curves,
     * and no roughness along an axis (NaN).
     */
    public static InflatedFigure withoutAxis(TriangleMesh mesh) {
        return new InflatedFigure(mesh, new double[0], List.of(), Double.NaN, Double.NaN, 0);
    }

    @Override
    public double[] spine() {
        return spine.clone();
    }
}
