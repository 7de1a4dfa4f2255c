package org.teddyx.ui;

import java.util.LinkedHashMap;
import java.util.Map;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.Route;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/**
 * The knobs that shape the figure (thesis Section III, "Polygonal mesh construction" and
 * "Smoothing"): the elevation (how far chordal points rise, in units of their mean edge length),
 * which elevation rule to use, the roundness (subdivisions of each sleeve arc), the smoothing of
 * the chordal axis and its iteration count, whether the figure is refined on quadrics, whether it
 * keeps to the thesis's route (no beautification, {@link Route#FAITHFUL}); and before all that
 * (thesis Section II), the triangulation it is made from and whether a pen's self-crossing
 * artefacts are repaired or, as the thesis does, the stroke refused; and the inflation, the
 * thesis's chordal one or the Poisson one beside it.
 */
public record FigureParameters(double elevation, ElevationMode elevationMode, int roundness, Smoothing smoothing,
                               int iterations, boolean refinement, boolean faithful, TriangulationMethod method,
                               InflationKind inflation, boolean repair) {
    public static final double MIN_ELEVATION = 0.1;
    public static final double MAX_ELEVATION = 5;
    public static final int MAX_ROUNDNESS = 32;
    public static final int MAX_ITERATIONS = 20;

    public FigureParameters {
        if (!(elevation >= MIN_ELEVATION && elevation <= MAX_ELEVATION)) {
            throw new IllegalArgumentException("elevation " + elevation + " outside " + MIN_ELEVATION + ".." + MAX_ELEVATION);
        }
        if (roundness < 0 || roundness > MAX_ROUNDNESS) {
            throw new IllegalArgumentException("roundness " + roundness + " outside 0.." + MAX_ROUNDNESS);
        }
        if (iterations < 0 || iterations > MAX_ITERATIONS) {
            throw new IllegalArgumentException("iterations " + iterations + " outside 0.." + MAX_ITERATIONS);
        }
        if (elevationMode == null || smoothing == null || method == null || inflation == null) {
            throw new IllegalArgumentException("elevation mode, smoothing, triangulation and inflation must be given");
        }
    }

    /** Beautified ({@link #faithful} false), from the exact CDT of the repaired stroke, unless said otherwise. */
    public FigureParameters(double elevation, ElevationMode elevationMode, int roundness, Smoothing smoothing, int iterations,
            boolean refinement) {
        this(elevation, elevationMode, roundness, smoothing, iterations, refinement, false, TriangulationMethod.EXACT,
                InflationKind.CHORDAL, true);
    }

    /**
     * The defaults: the exact CDT of the repaired stroke, the inflation's own
     * ({@link InflationOptions#DEFAULT}: the thesis's elevation rule at factor 1, round sleeves,
     * B-spline smoothing), then the beautification, which makes the refinement unnecessary (it is off).
     */
    public static FigureParameters defaults() {
        InflationOptions d = InflationOptions.DEFAULT;
        return new FigureParameters(d.elevation(), d.mode(), d.roundness(), d.smoothing(), d.iterations(), false);
    }

    /** The thesis's route exactly: the defaults without beautification, with the quadric refinement it runs after the B-splines (Section III). */
    public static FigureParameters thesis() {
        return defaults().withFaithful(true).withRefinement(true);
    }

    public FigureParameters withElevation(double e) {
        return new FigureParameters(e, elevationMode, roundness, smoothing, iterations, refinement, faithful, method, inflation, repair);
    }

    public FigureParameters withElevationMode(ElevationMode m) {
        return new FigureParameters(elevation, m, roundness, smoothing, iterations, refinement, faithful, method, inflation, repair);
    }

    public FigureParameters withRoundness(int r) {
        return new FigureParameters(elevation, elevationMode, r, smoothing, iterations, refinement, faithful, method, inflation, repair);
    }

    public FigureParameters withSmoothing(Smoothing s) {
        return new FigureParameters(elevation, elevationMode, roundness, s, iterations, refinement, faithful, method, inflation, repair);
    }

    public FigureParameters withIterations(int i) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, i, refinement, faithful, method, inflation, repair);
    }

    public FigureParameters withRefinement(boolean r) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, iterations, r, faithful, method, inflation, repair);
    }

    public FigureParameters withFaithful(boolean f) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, iterations, refinement, f, method, inflation, repair);
    }

    public FigureParameters withMethod(TriangulationMethod m) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, iterations, refinement, faithful, m, inflation, repair);
    }

    public FigureParameters withInflation(InflationKind k) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, iterations, refinement, faithful, method, k, repair);
    }

    public FigureParameters withRepair(boolean r) {
        return new FigureParameters(elevation, elevationMode, roundness, smoothing, iterations, refinement, faithful, method, inflation, r);
    }

    /** The pipeline's options for these parameters, keeping the thesis's 2D stages for the overlays. */
    public FigureOptions figureOptions() {
        return FigureOptions.DEFAULT.withMethod(method).withInflationKind(inflation).withInflation(inflationOptions())
                .withRoute(faithful ? Route.FAITHFUL : Route.BEAUTIFIED).withRefinement(refinement).withThesisStages(true);
    }

    /** The inflation these parameters ask for (everything but the route and the refinement). */
    public InflationOptions inflationOptions() {
        return new InflationOptions(elevation, elevationMode, roundness, smoothing, iterations);
    }

    /** The parameters as OBJ header lines record them, in a fixed order. */
    public Map<String, String> asHeader() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("elevation", Double.toString(elevation));
        m.put("elevation mode", elevationMode.word());
        m.put("roundness", Integer.toString(roundness));
        m.put("smoothing", smoothing.word());
        m.put("iterations", Integer.toString(iterations));
        m.put("refinement", refinement ? "on" : "off");
        m.put("route", faithful ? Route.FAITHFUL.word() : Route.BEAUTIFIED.word());
        m.put("triangulation", method.cliName());
        m.put("inflation", inflation.word());
        m.put("stroke repair", repair ? "on" : "off");
        return m;
    }
}
