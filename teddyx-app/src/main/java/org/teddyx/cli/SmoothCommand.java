package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.scribble.ScribbleSmoothing;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx smooth FIGURE.obj SCRIBBLE [--radius R] [--rounds K] [--report] -o OUT.obj}:
 * Teddy's smoothing under a scribble drawn in the figure file's own x-y plane (the figure seen
 * along its z axis), such as over the crease a sharp cut leaves.
 */
@CommandLine.Command(name = "smooth", description = "smooth a closed figure under a scribble (its x-y plane), such as the crease of a sharp cut")
final class SmoothCommand implements Command {
    /** The default brush radius, as a share of the figure's x-y diagonal (the window's share of its size). */
    static final double DEFAULT_RADIUS_SHARE = ScribbleSmoothing.DEFAULT_RADIUS_SHARE;
    static final int DEFAULT_ROUNDS = ScribbleSmoothing.DEFAULT_ROUNDS;

    @Parameters(index = "0", paramLabel = "FIGURE.obj", description = "the closed figure to smooth (OBJ, PLY or STL)")
    @WhenMissing("name the figure to smooth")
    private Path in;

    @Parameters(index = "1", paramLabel = "SCRIBBLE", description = "a JSON stroke or a .dat polyline in the figure file's own x-y plane")
    @WhenMissing("name the scribble")
    private Path scribbleFile;

    @Option(names = "--radius", paramLabel = "R", converter = OptionValues.SmoothingRadius.class,
            description = "the brush radius (default 5 %% of the figure's x-y diagonal)")
    private double radius = Double.NaN;

    @Option(names = "--rounds", paramLabel = "K", converter = OptionValues.SmoothingRounds.class,
            description = "rounds of Taubin's volume-keeping smoothing")
    private int rounds = DEFAULT_ROUNDS;

    @Mixin
    private FigureEditArguments edit = new FigureEditArguments();

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        FigureEditArguments.Inputs inputs = edit.read("smooth", in, scribbleFile, err);
        if (inputs == null) {
            return BAD_INPUT;
        }
        Path target = edit.target;
        double radius = this.radius;
        TriangleMesh figure = inputs.figure();
        Stroke scribble = inputs.polyline();
        MeshExport export = inputs.export();
        boolean report = edit.report;
        if (Double.isNaN(radius)) {
            double[] b = figure.bounds();
            radius = DEFAULT_RADIUS_SHARE * Math.hypot(b[3] - b[0], b[4] - b[1]);
        }
        ScribbleSmoothing.Smoothed smoothed;
        try {
            smoothed = ScribbleSmoothing.smooth(figure, scribble.xs(), scribble.ys(), radius, rounds);
        } catch (IllegalArgumentException e) {
            err.println("teddyx smooth: " + in.getFileName() + " by " + scribbleFile.getFileName() + ": " + e.getMessage());
            return BAD_INPUT;
        }
        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "smooth");
        header.put("input", in.getFileName().toString());
        header.put("scribble", scribbleFile.getFileName().toString());
        header.put("radius", String.format(Locale.ROOT, "%.6g", radius));
        header.put("rounds", Integer.toString(rounds));
        export.write(smoothed.mesh(), null, header, target);
        if (report) {
            out.printf(Locale.ROOT, "%s: %d of %d vertices under the brush (radius %.4g, %d rounds)%n", in, smoothed.vertices(),
                    figure.vertexCount(), radius, rounds);
            out.println("quality before: " + MeshQuality.of(figure).describe());
            out.println("quality after: " + MeshQuality.of(smoothed.mesh()).describe());
        }
        return OK;
    }
}
