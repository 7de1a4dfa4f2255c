package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.teddyx.figures.DelaunayIllustrations;
import org.teddyx.figures.InflationIllustrations;
import org.teddyx.figures.StageFigures;
import org.teddyx.figures.VertexAlignmentDrawings;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.io.AtomicFile;
import org.teddyx.samples.Samples;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx figures [STROKE] [--no-repair] -o DIR}: PNGs of each 2D stage, for a stroke
 * file or, without one, for every built-in sample.
 */
@CommandLine.Command(name = "figures", description = "write PNGs of each 2D stage for a stroke, or of every thesis illustration (1-26)"
        + " and drawing (1, 2) from the built-in samples; --method: the triangulation Illustrations 19-26 inflate (default: exact)")
final class FiguresCommand implements Command {
    @Parameters(paramLabel = "STROKE", arity = "0..1", description = "a stroke file; without one, the built-in samples")
    private Path stroke;

    @Option(names = "--no-repair", description = "reject pen artefacts instead of repairing them")
    private boolean noRepair;

    @Option(names = "--method", paramLabel = "thesis|exact", description = "the CDT Illustrations 19-26 inflate (default exact)")
    private TriangulationMethod method = TriangulationMethod.EXACT;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", required = true, description = "the folder to write the PNGs in")
    @WhenMissing("name the output folder with -o DIR")
    private Path dir;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        boolean repair = !noRepair;
        if (stroke != null && method != TriangulationMethod.EXACT) {
            throw new UsageException("--method chooses what Illustrations 19-26 inflate: it goes without a STROKE");
        }
        AtomicFile.checkFolder(dir); // before drawing dozens of pictures
        try {
            if (stroke != null) {
                report(out, StageFigures.write(StrokeInput.load(stroke, repair, -1), dir, ""));
            } else {
                for (String name : Samples.names()) {
                    report(out, StageFigures.write(unfiltered(name, repair), dir, name + "-"));
                }
                Stroke tenPoint = unfiltered("ten-point", repair), teddy = unfiltered("teddy", repair);
                // Illustrations 1-4 and 15-18: the strokes, their splits and the Teddy outline's later stages.
                report(out, StageFigures.illustrations(tenPoint, teddy, dir));
                // Illustrations 5-14: divide and conquer on the largest convex piece of the Teddy outline,
                // as the thesis shows it, and on the 10-point shape's.
                report(out, DelaunayIllustrations.write(teddy, dir, ""));
                report(out, DelaunayIllustrations.write(tenPoint, dir, "ten-point-"));
                // Drawings 1 and 2: the quadric's points on an optimal mesh and on a straight sleeve.
                report(out, VertexAlignmentDrawings.write(
                        TeddyPipeline.ofPolygon(sample("elongated", repair), FigureOptions.DEFAULT.faithful()).mesh(), dir));
                // Illustrations 19-26: the 3D construction, the humps and their B-spline cure.
                report(out, InflationIllustrations.write(new InflationIllustrations.Inputs(
                        flat("ten-point", repair, method), flat("elongated", repair, method), flat("teddy", repair, method),
                        flat("bean", repair, method)), dir));
            }
            return OK;
        } catch (InvalidStrokeException e) {
            err.println("teddyx figures: " + e.getMessage());
            return BAD_INPUT;
        }
    }

    /** The flat figure the 3D illustrations inflate, from the triangulation asked for. */
    private static PlanarFigure flat(String sample, boolean repair, TriangulationMethod method) {
        return TeddyPipeline.flat(sample(sample, repair), method);
    }

    private static Stroke sample(String name, boolean repair) {
        return StrokeInput.prepare(Samples.stroke(name), -1, repair, name);
    }

    /** A sample with every point it was drawn with: the 2D pictures show the stroke as it is. */
    private static Stroke unfiltered(String name, boolean repair) {
        return StrokeInput.prepare(Samples.stroke(name), 0, repair, name);
    }

    private static void report(PrintStream out, List<Path> files) {
        for (Path f : files) {
            out.println("wrote " + f);
        }
    }
}
