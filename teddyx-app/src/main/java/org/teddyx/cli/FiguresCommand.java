package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.teddyx.figures.InflationIllustrations;
import org.teddyx.figures.StageFigures;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.io.AtomicFile;
import org.teddyx.io.Quoted;
import org.teddyx.samples.Samples;

/**
 * {@code ./teddyx figures [STROKE] [--no-repair] -o DIR}: PNGs of each 2D stage, for a stroke
 * file or, without one, for every built-in sample.
 */
final class FiguresCommand implements Command {
    @Override
    public String name() {
        return "figures";
    }

    @Override
    public String synopsis() {
        return "figures [STROKE] [--no-repair] -o DIR";
    }

    @Override
    public String summary() {
        return "write PNGs of each 2D stage for a stroke, or of every thesis illustration (1-26) from the built-in samples";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        Path stroke = null, dir = null;
        boolean repair = true;
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            switch (a) {
                case "-o", "--output" -> dir = Path.of(OptionValues.value(args, ++i, a));
                case "--no-repair" -> repair = false;
                default -> {
                    if (a.startsWith("-") || stroke != null) {
                        throw new UsageException(a.startsWith("-") ? "unknown option " + Quoted.of(a) : "one stroke file at most");
                    }
                    stroke = Path.of(a);
                }
            }
        }
        if (dir == null) {
            throw new UsageException("name the output folder with -o DIR");
        }
        AtomicFile.checkFolder(dir); // before drawing dozens of pictures
        try {
            if (stroke != null) {
                report(out, StageFigures.write(StrokeInput.load(stroke, repair, -1), dir, ""));
            } else {
                for (String name : Samples.names()) {
                    Stroke sample = StrokeInput.prepare(Samples.stroke(name), 0, repair, name);
                    report(out, StageFigures.write(sample, dir, name + "-"));
                }
                // Illustrations 19-26: the 3D construction, the humps and their B-spline cure.
                report(out, InflationIllustrations.write(new InflationIllustrations.Inputs(
                        flat("ten-point", repair), flat("elongated", repair), flat("teddy", repair), flat("bean", repair)), dir));
            }
            return OK;
        } catch (InvalidStrokeException e) {
            err.println("teddyx figures: " + e.getMessage());
            return BAD_INPUT;
        }
    }

    private static PlanarFigure flat(String sample, boolean repair) {
        return TeddyPipeline.flat(StrokeInput.prepare(Samples.stroke(sample), -1, repair, sample));
    }

    private static void report(PrintStream out, List<Path> files) {
        for (Path f : files) {
            out.println("wrote " + f);
        }
    }
}
