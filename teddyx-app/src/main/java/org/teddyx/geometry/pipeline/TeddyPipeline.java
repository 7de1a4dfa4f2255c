package org.teddyx.geometry.pipeline;

import java.util.Optional;
import org.teddyx.geometry.chordal.ChordalAxis;
import org.teddyx.geometry.chordal.Pruning;
import org.teddyx.geometry.disc.DiscInflation;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.poisson.PoissonInflation;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.remesh.IsotropicRemesher;
import org.teddyx.geometry.remesh.SizeField;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.TriangleMesh;

/**
 * The one way from a stroke to its figure, for the window, the commands and the samples alike:
 * preparation (filter, repair, validation; thesis Section II), the CDT (exact, or the thesis's
 * approximate one when the options say so), the chordal axis pruned and fanned, the inflation
 * with its elevation and roundness and the B-spline smoothing (Section III), then, on the default
 * route, isotropic remeshing and fairing, and the quadric refinement when asked.
 */
public final class TeddyPipeline {
    private TeddyPipeline() {}

    /** The figure of a stroke as drawn or read, with the default filter and repair. */
    public static Figure build(Stroke raw, FigureOptions options) {
        return build(raw, -1, true, options);
    }

    /**
     * The figure of a stroke as drawn or read: filtered to {@code minDistance} (negative for the
     * default, relative to the stroke's size), repaired unless {@code repair} is false, validated.
     *
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException naming the first problem and where
     */
    public static Figure build(Stroke raw, double minDistance, boolean repair, FigureOptions options) {
        return ofPolygon(StrokePreparation.prepare(raw, minDistance, repair), options);
    }

    /** The figure of a polygon its caller has prepared ({@link StrokePreparation}). */
    public static Figure ofPolygon(Stroke polygon, FigureOptions options) {
        FlatStages flat = flatStages(polygon, options);
        Shaped shaped = shape(flat.planar(), options);
        return new Figure(flat, shaped.inflated(), shaped.mesh(), options);
    }

    /**
     * The 2D half of {@link #ofPolygon}: the stages of a prepared polygon up to the flat figure,
     * made from the CDT the options' method computes, with the thesis's stages when they ask.
     */
    public static FlatStages flatStages(Stroke polygon, FigureOptions options) {
        Optional<Triangulator.Stages> stages = options.thesisStages() ? Optional.of(Triangulator.stages(polygon)) : Optional.empty();
        Triangulation cdt = stages.map(s -> options.method() == TriangulationMethod.THESIS ? s.approximate() : s.flipped())
                .orElseGet(() -> Triangulator.triangulateValid(polygon, options.method()));
        Optional<ChordalAxis> initialAxis = stages.map(s -> ChordalAxis.of(cdt));
        Pruning.Result pruning = Pruning.of(cdt);
        return new FlatStages(polygon, stages, initialAxis, cdt, pruning, FlatFigures.of(pruning.triangulation()));
    }

    /** The 2D half alone: the flat figure of a prepared polygon (exact CDT, axis pruned and fanned, y up). */
    public static PlanarFigure flat(Stroke polygon) {
        return flat(polygon, TriangulationMethod.EXACT);
    }

    /** The flat figure of a prepared polygon made from the CDT {@code method} computes. */
    public static PlanarFigure flat(Stroke polygon, TriangulationMethod method) {
        return flatStages(polygon, FigureOptions.DEFAULT.withMethod(method)).planar();
    }

    /** The inflated figure and the final mesh of a flat figure. */
    public record Shaped(InflatedFigure inflated, TriangleMesh mesh) { }

    /**
     * Whether the options ask for a round chordal figure made well: the chordal inflation, round
     * (roundness above 0), on the beautified route, in either elevation mode. Its heights then come
     * from the stroke's medial radius ({@link DiscInflation}), which the chordal axis only
     * approximates, so that in Teddy's mode a circle gives a sphere, and in the thesis's mode the
     * figure keeps the thesis's measure at the axis without its humps; the thesis's route keeps the arcs.
     */
    public static boolean fromMedialRadius(FigureOptions options) {
        return options.inflationKind() == InflationKind.CHORDAL && options.route() == Route.BEAUTIFIED
                && options.inflation().roundness() > 0;
    }

    /** The 3D half of the pipeline: a flat figure inflated, smoothed, beautified and refined as the options say. */
    public static Shaped shape(PlanarFigure planar, FigureOptions options) {
        InflationOptions inflation = options.inflation();
        InflatedFigure inflated;
        SizeField sizing = null;
        if (options.inflationKind() == InflationKind.POISSON) {
            inflated = InflatedFigure.withoutAxis(PoissonInflation.inflate(planar, inflation.elevation()));
        } else if (fromMedialRadius(options)) {
            DiscInflation.Raised raised = DiscInflation.raise(planar, inflation.elevation(), inflation.mode());
            inflated = InflatedFigure.withoutAxis(raised.mesh());
            sizing = raised.sizing();
        } else {
            inflated = Inflation.inflate(planar, inflation);
        }
        TriangleMesh mesh = inflated.mesh();
        if (options.route() == Route.BEAUTIFIED) {
            mesh = IsotropicRemesher.remesh(mesh, options.remesh(), sizing);
        }
        if (options.refine()) {
            // Thesis Section III: the quadric-surface refinement runs last, on the smoothed mesh.
            mesh = QuadricRefiner.refine(mesh, RefineOptions.defaults().withIterations(options.refineIterations()));
        }
        return new Shaped(inflated, mesh);
    }
}
