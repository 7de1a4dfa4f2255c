package org.teddyx.geometry.pipeline;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.remesh.RemeshOptions;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/**
 * Everything that shapes a figure from its polygon: the triangulation it starts from, the
 * inflation's parameters, the route after it, and whether the quadric refinement runs last.
 *
 * @param method the triangulation the figure is made from: the exact CDT (the default), or the
 *     thesis's approximate CDT as the thesis inflated it (thesis Section II: convex split and
 *     divide-and-conquer Delaunay per piece, no flips)
 * @param inflationKind the thesis's chordal-axis inflation, or the Poisson one beside it
 * @param inflation elevation, roundness and smoothing (thesis Section III; the Poisson inflation
 *     takes only the elevation factor)
 * @param route the thesis's figure as it is, or beautified
 * @param remesh how the beautified route remeshes (unused on the faithful one)
 * @param refine whether the quadric-surface refinement runs after everything else
 * @param refineIterations its rounds
 * @param thesisStages whether to keep the thesis's 2D stages (convex split, approximate CDT and its
 *     flips) for pictures: the exact CDT then comes from Lawson's flips of the approximate one
 *     (thesis Section II) rather than from the faster exact route; the two give the same triangles.
 *     With {@link TriangulationMethod#THESIS} the figure is made from the stages' approximate CDT.
 */
public record FigureOptions(TriangulationMethod method, InflationKind inflationKind, InflationOptions inflation, Route route, RemeshOptions remesh,
        boolean refine, int refineIterations, boolean thesisStages) {
    /** The product's defaults: the exact CDT, the thesis's inflation, beautified, no refinement. */
    public static final FigureOptions DEFAULT = new FigureOptions(TriangulationMethod.EXACT, InflationKind.CHORDAL, InflationOptions.DEFAULT,
            Route.BEAUTIFIED, RemeshOptions.DEFAULT, false, RefineOptions.defaults().iterations(), false);

    public FigureOptions {
        if (method == null || inflationKind == null || inflation == null || route == null || remesh == null) {
            throw new IllegalArgumentException("triangulation, inflation, route and remeshing must be given");
        }
        if (refineIterations < 0 || refineIterations > 1000) {
            throw new IllegalArgumentException("refine iterations must be 0..1000, got " + refineIterations);
        }
    }

    /** The thesis's route exactly: no beautification; the refinement as asked. */
    public FigureOptions faithful() {
        return withRoute(Route.FAITHFUL);
    }

    public FigureOptions withMethod(TriangulationMethod m) {
        return new FigureOptions(m, inflationKind, inflation, route, remesh, refine, refineIterations, thesisStages);
    }

    public FigureOptions withInflationKind(InflationKind k) {
        return new FigureOptions(method, k, inflation, route, remesh, refine, refineIterations, thesisStages);
    }

    public FigureOptions withInflation(InflationOptions o) {
        return new FigureOptions(method, inflationKind, o, route, remesh, refine, refineIterations, thesisStages);
    }

    public FigureOptions withRoute(Route r) {
        return new FigureOptions(method, inflationKind, inflation, r, remesh, refine, refineIterations, thesisStages);
    }

    public FigureOptions withRemesh(RemeshOptions o) {
        return new FigureOptions(method, inflationKind, inflation, route, o, refine, refineIterations, thesisStages);
    }

    public FigureOptions withRefinement(boolean on) {
        return new FigureOptions(method, inflationKind, inflation, route, remesh, on, refineIterations, thesisStages);
    }

    public FigureOptions withRefineIterations(int k) {
        return new FigureOptions(method, inflationKind, inflation, route, remesh, refine, k, thesisStages);
    }

    public FigureOptions withThesisStages(boolean keep) {
        return new FigureOptions(method, inflationKind, inflation, route, remesh, refine, refineIterations, keep);
    }

    /** The options by name, in a fixed order, as the OBJ header records them: the triangulation first, always. */
    public Map<String, String> describe() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("triangulation", method.cliName());
        m.put("inflation", inflationKind.word());
        if (inflationKind == InflationKind.CHORDAL) {
            m.putAll(inflation.describe());
        } else {
            m.put("elevation", Double.toString(inflation.elevation()));
        }
        m.put("route", route.word());
        if (TeddyPipeline.fromMedialRadius(this)) {
            m.put("heights", inflation.mode() == ElevationMode.TEDDY ? "medial radius (Teddy's round profile, no chordal arcs)"
                    : "medial radius scaled to the thesis's measure (a round profile, no chordal arcs)");
        }
        if (route == Route.BEAUTIFIED) {
            m.put("remeshing", String.format(Locale.ROOT, "isotropic, %d rounds, %d fairing steps%s", remesh.iterations(),
                    remesh.fairingSteps(), remesh.edgeLength() > 0 ? ", edge length " + remesh.edgeLength() : ""));
        }
        m.put("refinement", refine ? "quadric, " + refineIterations + " iterations" : "off");
        return m;
    }
}
