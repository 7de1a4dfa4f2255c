package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.extrusion.Digging;
import org.teddyx.geometry.extrusion.Extruded;
import org.teddyx.geometry.extrusion.Extrusion;
import org.teddyx.geometry.extrusion.InvalidExtrusionException;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx extrude FIGURE.obj BASE SILHOUETTE [--back] [--dig] [--report] -o OUT.obj}: Teddy's
 * extrusion. BASE is a closed loop and SILHOUETTE a polyline, both in the figure file's own x-y
 * plane (the figure seen along its z axis), as JSON stroke files or {@code .dat} lists of points;
 * the loop lies on the front surface (the back one with {@code --back}), the silhouette starts
 * and ends at it and is the new part seen from the side; with {@code --dig} it is a cavity's
 * side view and the sweep goes into the figure (Teddy's digging).
 */
@CommandLine.Command(name = "extrude", description = "pull a new part out of a closed figure: a base loop on its surface"
        + " (its x-y plane) swept along a silhouette to a rounded cap")
final class ExtrudeCommand implements Command {
    @Parameters(index = "0", paramLabel = "FIGURE.obj", description = "the closed figure to extrude from (OBJ, PLY or STL)")
    @WhenMissing("name the figure to extrude from")
    private Path in;

    @Parameters(index = "1", paramLabel = "BASE",
            description = "the base loop, a JSON stroke or a .dat polygon in the figure file's own x-y plane")
    @WhenMissing("name the base loop")
    private Path baseFile;

    @Parameters(index = "2", paramLabel = "SILHOUETTE",
            description = "the new part seen from the side: a polyline from one side of the base to the other")
    @WhenMissing("name the silhouette stroke")
    private Path silhouetteFile;

    @Option(names = "--back", description = "the base lies on the back surface, not the front")
    private boolean back;

    @Option(names = "--dig", description = "dig a cavity into the figure along the silhouette instead of pulling a part out")
    private boolean dig;

    @Mixin
    private FigureEditArguments edit = new FigureEditArguments();

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        FigureEditArguments.Inputs inputs = edit.read("extrude", in, baseFile, err);
        if (inputs == null) {
            return BAD_INPUT;
        }
        Stroke silhouette;
        try {
            silhouette = StrokeFiles.read(silhouetteFile);
        } catch (InvalidStrokeException e) {
            err.println("teddyx extrude: " + e.getMessage());
            return BAD_INPUT;
        }
        TriangleMesh figure = inputs.figure();
        Stroke base = inputs.polyline();
        MeshExport export = inputs.export();
        Extruded extruded;
        try {
            extruded = dig ? Digging.dig(figure, base.xs(), base.ys(), silhouette.xs(), silhouette.ys(), back)
                    : Extrusion.extrude(figure, base.xs(), base.ys(), silhouette.xs(), silhouette.ys(), back);
        } catch (InvalidExtrusionException e) {
            err.println("teddyx extrude: " + in.getFileName() + " from " + baseFile.getFileName() + " along "
                    + silhouetteFile.getFileName() + ": " + e.getMessage());
            return BAD_INPUT;
        }
        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "extrude");
        header.put("input", in.getFileName().toString());
        header.put("base", baseFile.getFileName().toString());
        header.put("silhouette", silhouetteFile.getFileName().toString());
        header.put("surface", back ? "back" : "front");
        if (dig) {
            header.put("dig", "true");
        }
        export.write(extruded.mesh(), null, header, edit.target);
        if (edit.report) {
            double v0 = MeshQuality.volume(figure), v1 = MeshQuality.volume(extruded.mesh());
            out.printf(Locale.ROOT, "%s: %d triangles; %s the %s: a rim of %d vertices, %s of %d triangles "
                    + "reaching %.6g; %d triangles; volume %.6g -> %.6g (%.1f%%)%n", in, figure.triangleCount(),
                    dig ? "dug into" : "extruded from", back ? "back" : "front", extruded.rimVertices(), dig ? "a cavity" : "a new part",
                    extruded.newTriangles(), extruded.reach(), extruded.mesh().triangleCount(), v0, v1, 100 * v1 / v0);
            out.println("quality: " + MeshQuality.of(extruded.mesh()).describe());
        }
        return OK;
    }
}
