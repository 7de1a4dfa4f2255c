package org.teddyx.cli;

import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import picocli.CommandLine.Option;

/**
 * The options {@code inflate} and {@code humps} share (a picocli mixin): the triangulation the
 * figure is made from and the inflation's parameters (thesis Section III), defaults from
 * {@link InflationOptions#DEFAULT}.
 */
final class InflationArguments {
    @Option(names = "--method", paramLabel = "thesis|exact",
            description = "the CDT the figure is made from: the exact one, or the thesis's approximate one (default exact)")
    TriangulationMethod method = TriangulationMethod.EXACT;

    @Option(names = "--inflation", paramLabel = "chordal|poisson",
            description = "raise the stroke's inside along the chordal axis, or by the Poisson equation (default chordal)")
    InflationKind kind = InflationKind.CHORDAL;

    @Option(names = "--elevation", paramLabel = "F", converter = OptionValues.Elevation.class,
            description = "the elevation factor: heights are F times the chordal axis's distances (the thesis uses 1 to 4)")
    double elevation = InflationOptions.DEFAULT.elevation();

    @Option(names = "--elevation-mode", paramLabel = "thesis|teddy", description = "how the heights are taken (default thesis; on the default route both raise the figure from the stroke's medial radius: teddy a sphere from a circle, thesis lowered to the thesis's measure at the axis)")
    ElevationMode mode = InflationOptions.DEFAULT.mode();

    @Option(names = "--roundness", paramLabel = "N", converter = OptionValues.Roundness.class,
            description = "points inserted into each arc of the sleeves")
    int roundness = InflationOptions.DEFAULT.roundness();

    @Option(names = "--smooth", paramLabel = "none|bspline", description = "smooth the chordal heights with B-splines (default bspline)")
    Smoothing smoothing = InflationOptions.DEFAULT.smoothing();

    @Option(names = "--iterations", paramLabel = "K", converter = OptionValues.SmoothingIterations.class,
            description = "rounds of the B-spline smoothing")
    int iterations = InflationOptions.DEFAULT.iterations();

    /** The inflation's parameters as given. */
    InflationOptions options() {
        return InflationOptions.DEFAULT.withElevation(elevation).withMode(mode).withRoundness(roundness).withSmoothing(smoothing)
                .withIterations(iterations);
    }

    /** The pipeline's options with the triangulation and the inflation as given. */
    FigureOptions figureOptions() {
        return FigureOptions.DEFAULT.withMethod(method).withInflationKind(kind).withInflation(options());
    }
}
