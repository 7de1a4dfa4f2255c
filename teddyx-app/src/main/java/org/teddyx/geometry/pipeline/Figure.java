package org.teddyx.geometry.pipeline;

import java.util.Optional;
import org.teddyx.geometry.chordal.ChordalTriangulation;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.TriangleMesh;

/**
 * A stroke's figure and every stage on the way, each computed once: the polygon (filtered,
 * repaired, validated; sketchpad coordinates), the thesis's 2D stages when they were asked for,
 * the CDT the figure is made from (the exact one, or the thesis's approximate one as the options'
 * method says), the pruned and fanned triangulation, the flat figure the inflation lifts (y up),
 * the inflated and B-spline smoothed figure, and the final mesh (beautified and refined as the
 * options said).
 */
public record Figure(Stroke polygon, Optional<Triangulator.Stages> thesisStages, Triangulation cdt, ChordalTriangulation pruned,
        PlanarFigure planar, InflatedFigure inflated, TriangleMesh mesh, FigureOptions options) {
    public Figure {
        if (polygon == null || thesisStages == null || cdt == null || pruned == null || planar == null || inflated == null
                || mesh == null || options == null) {
            throw new IllegalArgumentException("every stage of a figure must be given");
        }
    }
}
