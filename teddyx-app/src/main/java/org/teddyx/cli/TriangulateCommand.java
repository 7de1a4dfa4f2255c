package org.teddyx.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.chordal.ChordalTriangulation;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.FlatStages;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.io.AtomicFile;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFormat;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx triangulate STROKE [--method thesis|exact] [--stage cdt|pruned] [--no-repair]
 * [--min-distance D] -o OUT.obj}: the 2D triangulation of a stroke as OBJ with z = 0.
 */
@CommandLine.Command(name = "triangulate",
        description = "write the 2D triangulation of a stroke (.json stroke file or poly2tri .dat) as OBJ (or PLY, STL), z = 0")
final class TriangulateCommand implements Command {
    /** The stage written: the CDT, or the pruned, fanned triangulation the inflation lifts. */
    enum Stage { cdt, pruned }

    @Parameters(paramLabel = "STROKE", description = "a JSON stroke file or a poly2tri .dat polygon")
    @WhenMissing("name a stroke file")
    private Path stroke;

    @Option(names = "--method", paramLabel = "thesis|exact",
            description = "the exact CDT, or the thesis's approximate one (default exact)")
    private TriangulationMethod method = TriangulationMethod.EXACT;

    @Option(names = "--stage", paramLabel = "cdt|pruned", converter = StageWord.class,
            description = "the constrained Delaunay triangulation, or the pruned, fanned one the inflation lifts (default cdt)")
    private Stage stage = Stage.cdt;

    @Option(names = "--no-repair", description = "reject pen artefacts instead of repairing them")
    private boolean noRepair;

    @Option(names = "--min-distance", paramLabel = "D", converter = OptionValues.MinDistance.class,
            description = "the filter's minimum distance between a JSON stroke's points (default: relative to its size)")
    private double minDistance = -1;

    @Mixin
    private ExportArguments exportArgs = new ExportArguments();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.obj|OUT.ply|OUT.stl", required = true, description = "the file to write")
    @WhenMissing("name the output with -o OUT.obj")
    private Path output;

    /** {@code --stage}: cdt or pruned. */
    static final class StageWord implements CommandLine.ITypeConverter<Stage> {
        @Override
        public Stage convert(String word) {
            for (Stage s : Stage.values()) {
                if (s.name().equals(word)) {
                    return s;
                }
            }
            throw new IllegalArgumentException("unknown stage " + Quoted.of(word) + " (cdt or pruned)");
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        MeshExport export = exportArgs.export(output);
        AtomicFile.check(output);
        boolean repair = !noRepair;
        try {
            Stroke polygon = StrokeInput.load(stroke, repair, minDistance);
            FlatStages flat = TeddyPipeline.flatStages(polygon, FigureOptions.DEFAULT.withMethod(method));
            Triangulation cdt = flat.cdt();
            List<String> comments = new ArrayList<>();
            comments.add("teddyx triangulate " + stroke.getFileName() + ": method " + method.cliName()
                    + ", stage " + stage + (repair ? "" : ", no repair"));
            if (stage == Stage.cdt) {
                comments.add(cdt.points().size() + " boundary points, " + cdt.triangles().size() + " triangles");
                write(export, output, comments, cdt.points(), cdt.triangles());
                out.println("wrote " + output + ": " + cdt.points().size() + " points, " + cdt.triangles().size() + " triangles");
            } else {
                ChordalTriangulation f = flat.pruned();
                comments.add("points 1-" + f.boundaryCount() + " are the stroke's; points " + (f.boundaryCount() + 1) + "-"
                        + f.points().size() + " are chordal-axis points");
                write(export, output, comments, f.points(), f.triangles());
                out.println("wrote " + output + ": " + f.points().size() + " points (" + f.chordalCount()
                        + " chordal), " + f.triangles().size() + " triangles");
            }
            return OK;
        } catch (InvalidStrokeException e) {
            err.println("teddyx triangulate: " + e.getMessage());
            return BAD_INPUT;
        }
    }

    /**
     * The triangulation as OBJ text exactly as always ({@code v x y 0}), or through the mesh export
     * for PLY, STL or a size: in the stroke's own frame (not centred), as the stroke file is.
     */
    private static void write(MeshExport export, Path output, List<String> comments, List<Point2> points, List<Triangle> triangles) throws IOException {
        if (export.format() == MeshFormat.OBJ && Double.isNaN(export.size()) && !export.objColors()) {
            PlanarObjWriter.write(output, comments, points, triangles);
            return;
        }
        double[] positions = new double[3 * points.size()];
        for (int i = 0; i < points.size(); i++) {
            positions[3 * i] = points.get(i).x();
            positions[3 * i + 1] = points.get(i).y();
        }
        int[] corners = new int[3 * triangles.size()];
        for (int t = 0; t < triangles.size(); t++) {
            for (int k = 0; k < 3; k++) {
                corners[3 * t + k] = triangles.get(t).corner(k);
            }
        }
        Map<String, String> header = new LinkedHashMap<>();
        for (int i = 0; i < comments.size(); i++) {
            header.put("note " + (i + 1), comments.get(i));
        }
        export.fromFile().write(new TriangleMesh(positions, corners), null, header, output);
    }
}
