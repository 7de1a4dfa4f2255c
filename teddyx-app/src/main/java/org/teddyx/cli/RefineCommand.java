package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.refine.SharpEdges;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.Distribution;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFiles;
import org.teddyx.mesh.io.MeshFormatException;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx refine IN.obj [--iterations K] [--report] -o OUT.obj}: quadric-surface
 * refinement (thesis Section III) of a closed mesh, written atomically; {@code --report} prints
 * the triangle-quality distributions before and after and the change in volume.
 */
@CommandLine.Command(name = "refine", description = "even out a closed mesh's triangles on local quadric surfaces, keeping sharp edges and colours")
final class RefineCommand implements Command {
    @Parameters(paramLabel = "IN.obj|IN.ply|IN.stl", description = "the closed mesh to refine")
    @WhenMissing("name the input mesh")
    private Path in;

    @Option(names = {"--iterations", "-k"}, paramLabel = "K", converter = OptionValues.RefineIterations.class,
            description = "rounds of the refinement")
    private int iterations = RefineOptions.defaults().iterations();

    @Option(names = "--report", description = "print the triangle-quality distributions before and after and the change in volume")
    private boolean report;

    @CommandLine.Mixin
    private ExportArguments exportArgs = new ExportArguments();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.obj|OUT.ply|OUT.stl", required = true, description = "the file to write")
    @WhenMissing("name the output with -o OUT.obj")
    private Path target;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        MeshExport export = exportArgs.export(target).fromFile(); // a file's figure is in its own frame: left in place
        AtomicFile.check(target); // before the refinement, not after it
        TriangleMesh mesh;
        HalfEdgeMesh half;
        try {
            mesh = MeshFiles.read(in).mesh();
            half = HalfEdgeMesh.of(mesh);
        } catch (MeshFormatException e) {
            err.println("teddyx refine: " + e.getMessage());
            return BAD_INPUT;
        } catch (NonManifoldMeshException e) {
            err.println("teddyx refine: " + in + ": " + e.getMessage());
            return BAD_INPUT;
        }
        RefineOptions options = RefineOptions.defaults().withIterations(iterations);
        long t0 = System.nanoTime();
        SharpEdges sharp = QuadricRefiner.refine(half, options);
        long t1 = System.nanoTime();
        TriangleMesh refined = half.toTriangleMesh();

        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "refine");
        header.put("input", in.getFileName().toString());
        header.put("iterations", Integer.toString(iterations));
        header.put("sharp angle (degrees)", String.format(Locale.ROOT, "%.4f", Math.toDegrees(options.sharpAngle())));
        export.write(refined, null, header, target);

        if (report) {
            out.printf(Locale.ROOT, "%s: %d vertices, %d triangles, %d sharp edges; %d iterations in %.1f ms%n", in,
                    mesh.vertexCount(), mesh.triangleCount(), sharp.count(), iterations, (t1 - t0) / 1e6);
            printDistribution(out, "minimum angle (degrees)", MeshQuality.minimumAngles(mesh),
                    MeshQuality.minimumAngles(refined), "%7.2f");
            printDistribution(out, "aspect ratio (1 = equilateral)", MeshQuality.aspectRatios(mesh),
                    MeshQuality.aspectRatios(refined), "%7.3f");
            double v0 = MeshQuality.volume(mesh), v1 = MeshQuality.volume(refined);
            out.printf(Locale.ROOT, "volume: before %.6g, after %.6g, change %+.4f%%%n", v0, v1, 100 * (v1 - v0) / v0);
            out.println("quality before: " + MeshQuality.of(mesh).describe());
            out.println("quality after: " + MeshQuality.of(refined).describe());
        }
        return OK;
    }

    private static void printDistribution(PrintStream out, String what, double[] before, double[] after, String number) {
        out.println(what + ":");
        out.println("  before  " + Distribution.of(before).format(number));
        out.println("  after   " + Distribution.of(after).format(number));
    }
}
