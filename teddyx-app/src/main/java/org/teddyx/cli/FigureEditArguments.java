package org.teddyx.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFiles;
import org.teddyx.mesh.io.MeshFormatException;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * What the commands that edit a figure file along a polyline ({@code cut}, {@code smooth}) share:
 * {@code -o}, {@code --report} and the export options (a picocli mixin), and reading the FIGURE
 * and POLYLINE files (each command names them) with one-line refusals. The polyline lies in the figure file's own x-y
 * plane, so the figure is written back in its file's frame.
 */
final class FigureEditArguments {
    @Option(names = "--report", description = "print counts and the quality figures")
    boolean report;

    @Mixin
    private ExportArguments export = new ExportArguments();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.obj|OUT.ply|OUT.stl", required = true, description = "the file to write")
    @WhenMissing("name the output with -o OUT.obj")
    Path target;

    /** The figure and the polyline as read, and how to write the result. */
    record Inputs(TriangleMesh figure, Stroke polyline, MeshExport export) {}

    /**
     * Reads both files after checking the output can be written, or prints one line on {@code err}
     * and returns null.
     *
     */
    Inputs read(String command, Path figure, Path polyline, PrintStream err) throws IOException, UsageException {
        MeshExport out = export.export(target).fromFile();
        AtomicFile.check(target); // before the work, not after it
        TriangleMesh mesh;
        Stroke line;
        try {
            mesh = MeshFiles.read(figure).mesh();
        } catch (MeshFormatException e) {
            err.println("teddyx " + command + ": " + e.getMessage());
            return null;
        }
        try {
            line = StrokeFiles.read(polyline);
        } catch (InvalidStrokeException e) {
            err.println("teddyx " + command + ": " + e.getMessage());
            return null;
        }
        return new Inputs(mesh, line, out);
    }
}
