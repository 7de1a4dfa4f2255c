package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.teddyx.geometry.inflation.HumpsTable;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.io.Quoted;

/**
 * {@code ./teddyx humps STROKE [options]}: the thesis's "humps" finding and its B-spline cure as
 * a table, the roughness of the chordal heights for elevation factors 1 to 4, raw and smoothed.
 */
final class HumpsCommand implements Command {
    private final FlatFigureSource source;

    HumpsCommand(FlatFigureSource source) {
        this.source = source;
    }

    @Override
    public String name() {
        return "humps";
    }

    @Override
    public String synopsis() {
        return "humps STROKE [--method thesis|exact] [--elevation-mode thesis|teddy] [--roundness N] [--iterations K]";
    }

    @Override
    public String summary() {
        return "roughness of the chordal heights for elevation factors 1-4, without and with B-spline smoothing;"
                + " --method thesis measures the figure of the thesis's approximate CDT (default: exact)";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        InflationArguments parsed = InflationArguments.parse(args);
        if (parsed.kind != InflationKind.CHORDAL) {
            throw new UsageException("--inflation " + parsed.kind.word() + ": the humps are measured along the chordal axis, which only the chordal inflation has");
        }
        if (parsed.rest.size() != 1 || parsed.rest.get(0).startsWith("-")) {
            throw new UsageException(parsed.rest.isEmpty() ? "name the stroke file"
                    : "unexpected " + Quoted.of(String.join(" ", parsed.rest)));
        }
        PlanarFigure figure;
        try {
            figure = source.read(Path.of(parsed.rest.get(0)), parsed.method);
        } catch (InvalidStrokeException e) {
            err.println("teddyx humps: " + e.getMessage());
            return BAD_INPUT;
        }
        out.print(HumpsTable.format(HumpsTable.of(figure, parsed.options)));
        return OK;
    }
}
