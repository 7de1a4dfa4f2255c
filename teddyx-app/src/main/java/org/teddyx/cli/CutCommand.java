package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.cutting.Cut;
import org.teddyx.geometry.cutting.CutSide;
import org.teddyx.geometry.cutting.Cutting;
import org.teddyx.geometry.cutting.InvalidCutException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx cut FIGURE.obj STROKE [--keep right|left] [--sharp] [--report] -o OUT.obj}: Teddy's
 * cutting. STROKE is a polyline in the figure file's own x-y plane (the figure seen along its z
 * axis), as a JSON stroke file or a {@code .dat} list of points; the part of the figure on the
 * stroke's left goes, its right stays (or the other way with {@code --keep left}), closed by a
 * flat cut face whose rim is rounded ({@code --sharp}: left a sharp edge, as Teddy's).
 */
@CommandLine.Command(name = "cut", description = "cut a closed figure with a stroke across it (its x-y plane), keeping one side,"
        + " the cut face closed and its rim rounded")
final class CutCommand implements Command {
    @Parameters(index = "0", paramLabel = "FIGURE.obj", description = "the closed figure to cut (OBJ, PLY or STL)")
    @WhenMissing("name the figure to cut")
    private Path in;

    @Parameters(index = "1", paramLabel = "STROKE",
            description = "the cutting stroke, a JSON stroke or a .dat polyline in the figure file's own x-y plane")
    @WhenMissing("name the cutting stroke")
    private Path strokeFile;

    @Option(names = "--keep", paramLabel = "right|left", converter = SideWord.class,
            description = "the side of the stroke that stays (default right)")
    private CutSide keep = CutSide.RIGHT;

    @Option(names = "--sharp", description = "leave the cut face's rim a sharp edge, as Teddy's")
    private boolean sharp;

    @Mixin
    private FigureEditArguments edit = new FigureEditArguments();

    /** {@code --keep}: right or left. */
    static final class SideWord implements CommandLine.ITypeConverter<CutSide> {
        @Override
        public CutSide convert(String word) {
            CutSide side = CutSide.parse(word);
            if (side == null) {
                throw new OptionValues.Refused(option -> option + " takes right or left, not " + Quoted.of(word));
            }
            return side;
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        FigureEditArguments.Inputs inputs = edit.read("cut", in, strokeFile, err);
        if (inputs == null) {
            return BAD_INPUT;
        }
        Path target = edit.target;
        TriangleMesh figure = inputs.figure();
        Stroke stroke = inputs.polyline();
        MeshExport export = inputs.export();
        boolean report = edit.report;
        Cut cut;
        try {
            cut = Cutting.cut(figure, stroke.xs(), stroke.ys(), keep, !sharp);
        } catch (InvalidCutException e) {
            err.println("teddyx cut: " + in.getFileName() + " by " + strokeFile.getFileName() + ": " + e.getMessage());
            return BAD_INPUT;
        }
        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "cut");
        header.put("input", in.getFileName().toString());
        header.put("stroke", strokeFile.getFileName().toString());
        header.put("kept", keep.word() + " of the stroke");
        header.put("rim", cut.rounded() ? "rounded" : sharp ? "sharp" : cut.roundedFaces() == 0 ? "sharp (rounding would cross or fold the figure)"
                : String.format(Locale.ROOT, "rounded but on %d of the %d cut faces, sharp there (rounding would cross or fold the figure)",
                        cut.faces() - cut.roundedFaces(), cut.faces()));
        export.write(cut.mesh(), null, header, target);
        if (report) {
            double v0 = MeshQuality.volume(figure), v1 = MeshQuality.volume(cut.mesh());
            out.printf(Locale.ROOT, "%s: %d triangles; kept the %s of the stroke: %d triangles, %d cut face%s of %d triangles; "
                    + "volume %.6g -> %.6g (%.1f%%)%n", in, figure.triangleCount(), keep.word(), cut.mesh().triangleCount(), cut.faces(),
                    cut.faces() == 1 ? "" : "s", cut.faceTriangles(), v0, v1, 100 * v1 / v0);
            if (!sharp && !cut.rounded()) {
                out.println("rim: " + cut.sharpNote());
            }
            out.println("quality: " + MeshQuality.of(cut.mesh()).describe());
        }
        return OK;
    }
}
