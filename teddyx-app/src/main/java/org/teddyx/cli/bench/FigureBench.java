package org.teddyx.cli.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.teddyx.cli.Command;
import org.teddyx.cli.OptionValues;
import org.teddyx.geometry.pipeline.Figure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.Distribution;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.samples.PenBlobs;
import org.teddyx.ui.FigureParameters;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code ./teddyx bench figure [--runs N] [--warm-ups N]}: the time from pen-up to figure, as the window spends
 * it ({@link TeddyPipeline} with the thesis's 2D stages kept for the overlays), for generated pen
 * blobs of 300 and 3,000 points, on the thesis's route (with and without the refinement it runs
 * after the B-splines) and on the beautified one, side by side in one run: the routes take turns
 * on every run, so a machine that slows down slows them all. One line per route and size, with
 * the median and the 90th percentile, then each route's figure's quality.
 */
@CommandLine.Command(name = "figure", description = "pen-up to figure for 300- and 3,000-point strokes, thesis route beside the beautified one")
final class FigureBench implements Command {
    /**
     * Figures made before the timed ones. The JIT takes some 60-70 figures to compile the
     * remesher's loops fully: at 300 points the median of each ten beautified figures in turn went
     * 84, 63, 58, 42, 45, 42, 44, 35, 35 ms and stayed there; after 3 warm-ups the median measured
     * the JIT's progress, not the figure. The first figure of a fresh JVM is printed too.
     */
    static final int WARM_UPS = 100;

    @Option(names = "--runs", paramLabel = "N", converter = OptionValues.BenchRuns.class, description = "timed runs of each route")
    private int runs = 15;

    @Option(names = "--warm-ups", paramLabel = "N", converter = OptionValues.BenchWarmUps.class, description = "runs before the timed ones")
    private int warmUps = WARM_UPS;

    private record Route(String name, FigureOptions options) { }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        List<Route> routes = List.of(new Route("faithful", FigureParameters.thesis().withRefinement(false).figureOptions()),
                new Route("faithful, refined", FigureParameters.thesis().figureOptions()),
                new Route("beautified", FigureParameters.defaults().figureOptions()));
        List<String> quality = new ArrayList<>();
        double[] first = new double[routes.size()];
        boolean cold = true;
        for (int points : new int[] {300, 3000}) {
            Stroke stroke = PenBlobs.of(points, new Random(7));
            double[][] ms = new double[routes.size()][runs];
            Figure[] last = new Figure[routes.size()];
            for (int r = -warmUps; r < runs; r++) {
                for (int k = 0; k < routes.size(); k++) {
                    long t0 = System.nanoTime();
                    last[k] = TeddyPipeline.build(stroke, -1, true, routes.get(k).options());
                    long t1 = System.nanoTime();
                    if (cold && r == -warmUps) {
                        first[k] = (t1 - t0) / 1e6;
                    }
                    if (r >= 0) {
                        ms[k][r] = (t1 - t0) / 1e6;
                    }
                }
            }
            cold = false;
            for (int k = 0; k < routes.size(); k++) {
                double[] s = ms[k].clone();
                Arrays.sort(s);
                out.printf(Locale.ROOT, "%s %d points: median %.1f ms, p90 %.1f ms (%d points after the filter, %d triangles)%n",
                        routes.get(k).name(), points, Distribution.rank(s, 0.5), Distribution.rank(s, 0.9),
                        last[k].polygon().size(), last[k].mesh().triangleCount());
                quality.add(String.format(Locale.ROOT, "%s %d points: %s", routes.get(k).name(), points,
                        MeshQuality.of(last[k].mesh()).describe()));
            }
        }
        StringBuilder firsts = new StringBuilder();
        for (int k = 0; k < routes.size(); k++) {
            firsts.append(k == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%s %.1f ms", routes.get(k).name(), first[k]));
        }
        out.printf(Locale.ROOT, "the first figure of each route in this JVM (300 points, before the JIT has compiled it): %s%n", firsts);
        out.printf(Locale.ROOT, "%d runs after %d warm-ups, the routes in turn on each; quality of the last figure:%n", runs, warmUps);
        quality.forEach(out::println);
        return Command.OK;
    }
}
