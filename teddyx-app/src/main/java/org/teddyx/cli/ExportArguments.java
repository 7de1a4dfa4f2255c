package org.teddyx.cli;

import java.nio.file.Path;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFormat;
import picocli.CommandLine.Option;

/**
 * The options every command that writes a mesh takes (a picocli mixin): {@code --format
 * obj|ply|stl} (default: the {@code -o} file's extension, else obj), {@code --size L} (the longest
 * side becomes L units; millimetres in STL) and {@code --obj-colors} (an OBJ's {@code v} lines
 * carry the vertex colours). A figure made from a sketch is centred on the origin with the
 * sketch's up as +y; a figure read from a file stays in place ({@link org.teddyx.mesh.ExportPlacement}).
 */
final class ExportArguments {
    @Option(names = "--format", paramLabel = "obj|ply|stl", description = "the file format (default: the -o file's extension, else obj)")
    private MeshFormat format;

    @Option(names = "--size", paramLabel = "L", converter = OptionValues.ExportSize.class,
            description = "scale the figure so that its longest side is L units (millimetres in STL)")
    private double size = Double.NaN;

    @Option(names = "--obj-colors", description = "an OBJ file's v lines carry the vertex colours")
    private boolean objColors;

    /** The export to {@code target}: the format asked for or the one its extension names. */
    MeshExport export(Path target) throws UsageException {
        MeshFormat f = format != null ? format : MeshFormat.ofFile(target, MeshFormat.OBJ);
        if (objColors && f != MeshFormat.OBJ) {
            throw new UsageException("--obj-colors is for OBJ files (" + f.extension() + " writes "
                    + (f.carriesColors() ? "its colours always" : "no colours") + ")");
        }
        return new MeshExport(f, objColors, size, true);
    }
}
