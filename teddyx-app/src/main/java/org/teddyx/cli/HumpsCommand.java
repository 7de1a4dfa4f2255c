package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import org.teddyx.geometry.inflation.HumpsTable;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx humps STROKE [options]}: the thesis's "humps" finding and its B-spline cure as
 * a table, the roughness of the chordal heights for elevation factors 1 to 4, raw and smoothed,
 * of the flat figure the pipeline's 2D half makes ({@link TeddyPipeline#flatStages}).
 */
@CommandLine.Command(name = "humps", description = "roughness of the chordal heights for elevation factors 1-4, without and with"
        + " B-spline smoothing; --method thesis measures the figure of the thesis's approximate CDT (default: exact)")
final class HumpsCommand implements Command {
    private final StrokeSource source;

    @Parameters(paramLabel = "STROKE", description = "a JSON stroke file or a poly2tri .dat polygon")
    @WhenMissing("name the stroke file")
    private Path stroke;

    @Mixin
    private InflationArguments inflation = new InflationArguments();

    HumpsCommand() {
        this(StrokeSource.FILES);
    }

    /** With the polygons {@code source} gives for the STROKE argument (for the tests). */
    HumpsCommand(StrokeSource source) {
        this.source = source;
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        if (inflation.kind != InflationKind.CHORDAL) {
            throw new UsageException("--inflation " + inflation.kind.word()
                    + ": the humps are measured along the chordal axis, which only the chordal inflation has");
        }
        PlanarFigure figure;
        try {
            figure = TeddyPipeline.flatStages(source.polygon(stroke), inflation.figureOptions()).planar();
        } catch (InvalidStrokeException e) {
            err.println("teddyx humps: " + e.getMessage());
            return BAD_INPUT;
        }
        out.print(HumpsTable.format(HumpsTable.of(figure, inflation.options())));
        return OK;
    }
}
