package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.joining.InvalidJoinException;
import org.teddyx.geometry.joining.Join;
import org.teddyx.geometry.joining.JoinDepth;
import org.teddyx.geometry.joining.Joining;
import org.teddyx.geometry.joining.NewPart;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx add FIGURE.obj STROKE [--depth front|back|through|Z] [--blend R] [--report] -o OUT.obj}:
 * a new part joined to a figure (Monster Mash's parts). STROKE is a closed stroke in the figure
 * file's own x-y plane (the figure seen along its z axis), inflated by the pipeline as
 * {@code inflate} would ({@link NewPart}), lying over the stroke in the figure's frame (not
 * centred), and moved in z to the depth asked for; the two are merged into one closed surface
 * with a blended seam.
 */
@CommandLine.Command(name = "add", description = "add a part inflated from a closed stroke (the figure's x-y plane) in front of the"
        + " figure (default), behind it, through it or moved by Z, merged into one closed figure with a seam blended over R"
        + " (default 3% of its size)")
final class AddCommand implements Command {
    @Parameters(index = "0", paramLabel = "FIGURE.obj", description = "the closed figure to add to (OBJ, PLY or STL)")
    @WhenMissing("name the figure to add to")
    private Path in;

    @Parameters(index = "1", paramLabel = "STROKE",
            description = "the new part's closed stroke, a JSON stroke or a .dat polygon in the figure file's own x-y plane")
    @WhenMissing("name the new part's stroke")
    private Path strokeFile;

    @Option(names = "--depth", paramLabel = "front|back|through|Z", converter = DepthWord.class,
            description = "where the part goes in depth: in front of the figure (default), behind it, through its middle, or moved by Z")
    private JoinDepth depth = JoinDepth.FRONT;

    @Option(names = "--blend", paramLabel = "R", converter = OptionValues.BlendRadius.class,
            description = "the seam's blend radius (default 3 %% of the figure's diagonal; 0: a sharp seam)")
    private double blend = Double.NaN;

    @Mixin
    private FigureEditArguments edit = new FigureEditArguments();

    /** {@code --depth}: front, back, through or a z offset. */
    static final class DepthWord implements CommandLine.ITypeConverter<JoinDepth> {
        @Override
        public JoinDepth convert(String word) {
            JoinDepth d = JoinDepth.parse(word);
            if (d == null) {
                throw new OptionValues.Refused(option -> option + " takes front, back, through or a z offset, not " + Quoted.of(word));
            }
            return d;
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        double blend = this.blend;
        FigureEditArguments.Inputs inputs = edit.read("add", in, strokeFile, err);
        if (inputs == null) {
            return BAD_INPUT;
        }
        Path target = edit.target;
        TriangleMesh figure = inputs.figure();
        MeshExport export = inputs.export();
        // Prepared as inflate prepares it: a .dat polygon as given, a JSON stroke filtered; errors name the file.
        boolean dat = strokeFile.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".dat");
        TriangleMesh part;
        try {
            part = NewPart.of(inputs.polyline(), dat ? 0 : -1);
        } catch (InvalidStrokeException e) {
            throw e.prefixed(strokeFile.getFileName() + ": ");
        }
        if (Double.isNaN(blend)) {
            blend = Joining.defaultBlend(figure);
        }
        long start = System.nanoTime();
        Join join;
        try {
            join = Joining.join(figure, part, depth, blend);
        } catch (InvalidJoinException e) {
            err.println("teddyx add: " + in.getFileName() + " and " + strokeFile.getFileName() + ": " + e.getMessage());
            return BAD_INPUT;
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "add");
        header.put("input", in.getFileName().toString());
        header.put("stroke", strokeFile.getFileName().toString());
        header.put("depth", depth.word() + String.format(Locale.ROOT, " (the part moved by z %+.6g)", join.offset()));
        header.put("blend", String.format(Locale.ROOT, "%.6g", blend));
        export.write(join.mesh(), null, header, target);
        if (edit.report) {
            double v0 = MeshQuality.volume(figure), vp = MeshQuality.volume(part), v1 = MeshQuality.volume(join.mesh());
            out.printf(Locale.ROOT, "%s: %d triangles, volume %.6g; new part: %d triangles, volume %.6g, moved by z %+.6g (%s);"
                    + " joined: %d triangles, volume %.6g (%.1f%% of the sum); grid step %.4g (%d points, %d triangles extracted),"
                    + " blend %.4g; %.2f s%n", in, figure.triangleCount(), v0, part.triangleCount(), vp, join.offset(), depth.word(),
                    join.mesh().triangleCount(), v1, 100 * v1 / (v0 + vp), join.spacing(), join.gridPoints(), join.extractedTriangles(),
                    blend, seconds);
            out.println("quality: " + MeshQuality.of(join.mesh()).describe());
        }
        return OK;
    }
}
