package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.pipeline.Figure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.Route;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import picocli.CommandLine;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx inflate STROKE [options] -o OUT.obj}: the stroke through the whole pipeline
 * ({@link TeddyPipeline}) to a closed 3D figure (thesis Sections II and III), from the exact CDT or,
 * with {@code --method thesis}, the thesis's approximate one, beautified unless {@code --faithful},
 * written as OBJ (or PLY, STL) with the parameters in its header.
 */
@CommandLine.Command(name = "inflate", description = "inflate a stroke into a closed 3D figure (OBJ, PLY or STL, centred on the origin;"
        + " --size L scales its longest side to L), beautified unless --faithful (the thesis's figure exactly);"
        + " --method thesis inflates the thesis's approximate CDT (default: exact); --inflation poisson raises the stroke's"
        + " inside by the Poisson equation instead of the chordal axis; --report prints counts, hump roughness"
        + " and the mesh's quality")
final class InflateCommand implements Command {
    private final StrokeSource source;

    @Parameters(paramLabel = "STROKE", description = "a JSON stroke file or a poly2tri .dat polygon")
    @WhenMissing("name the stroke file")
    private Path stroke;

    @Mixin
    private InflationArguments inflation = new InflationArguments();

    @Option(names = "--faithful", description = "the thesis's figure exactly: no remeshing, no fairing")
    private boolean faithful;

    @Option(names = "--refine", description = "add the quadric-surface refinement")
    private boolean refine;

    @Option(names = "--refine-iterations", paramLabel = "K", converter = OptionValues.RefineIterations.class,
            description = "the refinement's iterations (implies --refine)")
    private Integer refineIterations;

    @Option(names = "--report", description = "print counts, the hump roughness and the mesh's quality")
    private boolean report;

    @Mixin
    private ExportArguments exportArgs = new ExportArguments();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.obj|OUT.ply|OUT.stl", required = true, description = "the file to write")
    @WhenMissing("name the output file with -o OUT.obj")
    private Path target;

    InflateCommand() {
        this(StrokeSource.FILES);
    }

    /** With the polygons {@code source} gives for the STROKE argument (for the tests). */
    InflateCommand(StrokeSource source) {
        this.source = source;
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        MeshExport export = exportArgs.export(target);
        AtomicFile.check(target); // before the work, which a refinement makes long
        FigureOptions options = inflation.figureOptions().withRoute(faithful ? Route.FAITHFUL : Route.BEAUTIFIED)
                .withRefinement(refine || refineIterations != null)
                .withRefineIterations(refineIterations != null ? refineIterations : RefineOptions.defaults().iterations());
        Figure figure;
        try {
            figure = TeddyPipeline.ofPolygon(source.polygon(stroke), options);
        } catch (InvalidStrokeException e) {
            err.println("teddyx inflate: " + e.getMessage());
            return BAD_INPUT;
        }
        InflatedFigure inflated = figure.inflated();
        TriangleMesh mesh = figure.mesh();
        Map<String, String> header = new LinkedHashMap<>();
        header.put("generator", "teddyx inflate");
        header.put("stroke", String.valueOf(stroke.getFileName()));
        header.putAll(options.describe());
        boolean axis = !Double.isNaN(inflated.roughness());  // the Poisson and disc inflations have no axis to be rough along
        if (axis) {
            header.put("roughness", format(inflated.roughness()));
            header.put("sleeve roughness", format(inflated.sleeveRoughness()));
        }
        export.write(mesh, null, header, target);
        if (report) {
            out.println("vertices " + mesh.vertexCount());
            out.println("faces " + mesh.triangleCount());
            if (axis) {
                out.println("roughness " + format(inflated.roughness()));
                out.println("sleeve roughness " + format(inflated.sleeveRoughness()));
                out.println("chordal points kept in plane " + inflated.pointsKeptInPlane());
            }
            out.println("quality: " + MeshQuality.of(mesh).describe());
        }
        return OK;
    }

    private static String format(double v) {
        return String.format(Locale.ROOT, "%.6f", v);
    }
}
