package org.teddyx.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.io.AtomicFile;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFiles;
import org.teddyx.mesh.io.MeshFormatException;

/**
 * What the commands that edit a figure file along a polyline ({@code cut}, {@code smooth},
 * {@code extrude} with its base loop) share: the FIGURE and POLYLINE arguments, {@code -o},
 * {@code --report} and the export options, and reading the two files with one-line refusals. The
 * polyline lies in the figure file's own x-y plane, so the figure is written back in its file's frame.
 */
final class FigureEditArguments {
    Path figure;
    Path polyline;
    Path target;
    boolean report;
    private final ExportArguments export = new ExportArguments();

    /** The figure and the polyline as read, and how to write the result. */
    record Inputs(TriangleMesh figure, Stroke polyline, MeshExport export) {}

    /**
     * Takes {@code args[i]} when it is one of the shared arguments.
     *
     * @return the index of its last word, or -1 when it is an option of the command's own
     */
    int accept(List<String> args, int i) throws UsageException {
        int used = export.accept(args, i);
        if (used >= 0) {
            return used;
        }
        String a = args.get(i);
        switch (a) {
            case "-o", "--output" -> {
                target = Path.of(OptionValues.value(args, i + 1, a));
                return i + 1;
            }
            case "--report" -> {
                report = true;
                return i;
            }
            default -> {
                if (a.startsWith("-")) {
                    return -1;
                }
                if (figure == null) {
                    figure = Path.of(a);
                } else if (polyline == null) {
                    polyline = Path.of(a);
                } else {
                    throw new UsageException("unexpected argument " + Quoted.of(a));
                }
                return i;
            }
        }
    }

    /**
     * Reads both files after checking the output can be written, or prints one line on {@code err}
     * and returns null.
     *
     * @param figureWhat and {@code polylineWhat} name what is missing (e.g. "the figure to cut")
     */
    Inputs read(String command, String figureWhat, String polylineWhat, PrintStream err) throws IOException, UsageException {
        if (figure == null || polyline == null || target == null) {
            throw new UsageException(figure == null ? "name " + figureWhat : polyline == null ? "name " + polylineWhat
                    : "name the output with -o OUT.obj");
        }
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
