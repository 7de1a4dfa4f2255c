package org.teddyx.mesh.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.mesh.ExportPlacement;
import org.teddyx.mesh.TriangleMesh;

/**
 * How a figure leaves TeddyX: the format, whether an OBJ carries the vertex colours, the size of
 * its longest side (NaN keeps the figure's own), and whether it was made from a sketch. Every
 * export is placed by {@link ExportPlacement} (a sketched figure centred on the origin and turned
 * so the sketch's up is +y; a file's figure left in place) and written atomically; the header (OBJ and PLY comments) records the
 * placement so it can be undone.
 *
 * @param size the longest side in the file's units (millimetres for STL), or NaN to keep the size
 * @param fromSketch the figure was made from a sketch (it lies where the stroke lay on the pad), not read from a file in its own frame
 */
public record MeshExport(MeshFormat format, boolean objColors, double size, boolean fromSketch) {
    /** The default for a sketched figure written to {@code target}: the format its extension names (else OBJ), no OBJ colours, the size kept. */
    public static MeshExport forFile(Path target) {
        return new MeshExport(MeshFormat.ofFile(target, MeshFormat.OBJ), false, Double.NaN, true);
    }

    public MeshExport withSize(double size) {
        return new MeshExport(format, objColors, size, fromSketch);
    }

    public MeshExport withFormat(MeshFormat format) {
        return new MeshExport(format, objColors, size, fromSketch);
    }

    /** The same export for a figure read from a file, which stays where it is (scaled about its centre with a size). */
    public MeshExport fromFile() {
        return new MeshExport(format, objColors, size, false);
    }

    /** Places {@code mesh} and writes it to {@code target}; {@code cornerNormals} (or null) only go into an OBJ. */
    public void write(TriangleMesh mesh, float[] cornerNormals, Map<String, String> parameters, Path target)
            throws IOException {
        TriangleMesh placed = ExportPlacement.place(mesh, size, fromSketch);
        Map<String, String> header = new LinkedHashMap<>(parameters);
        double[] b = mesh.bounds();
        double s = ExportPlacement.scale(mesh, size);
        header.put("placement", fromSketch ? String.format(Locale.ROOT,
                "centred (the box's centre %.6g %.6g %.6g moved to the origin), scaled by %.6g",
                (b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, s)
                : String.format(Locale.ROOT, "in place, scaled by %.6g about the box's centre", s));
        switch (format) {
            case OBJ -> ObjWriter.write(placed, cornerNormals, header, objColors, target);
            case PLY -> PlyWriter.write(placed, header, target);
            case STL -> StlWriter.write(placed, target);
        }
    }
}
