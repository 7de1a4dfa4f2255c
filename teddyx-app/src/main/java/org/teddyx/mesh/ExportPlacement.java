package org.teddyx.mesh;

/**
 * Where an exported figure lands in another program (Blender, MeshLab, a slicer). A figure made
 * from a sketch is already y up (the flat figure negates the sketchpad's downward y, so the top of
 * the pad is +y and the figure faces +z, towards the one who drew it), but it lies a few hundred
 * units from the origin, where the stroke was on the pad: it is centred (its bounding box's centre
 * on the origin), and neither turned nor mirrored. A figure read from a file is already in its
 * author's frame and stays where it is, so saving or refining a file gives it back in place.
 * Either is scaled uniformly when a size is asked for, about its box's centre, so its longest side
 * has that length.
 */
public final class ExportPlacement {
    private ExportPlacement() {}

    /**
     * {@code mesh} centred when it is {@code fromSketch} (left in place otherwise) and, unless
     * {@code size} is NaN, scaled so that its longest side is {@code size}; its colours and
     * triangles unchanged.
     */
    public static TriangleMesh place(TriangleMesh mesh, double size, boolean fromSketch) {
        double[] b = mesh.bounds();
        double cx = (b[0] + b[3]) / 2, cy = (b[1] + b[4]) / 2, cz = (b[2] + b[5]) / 2;
        double s = scale(mesh, size);
        if (!fromSketch && s == 1) {
            return mesh;
        }
        // A file's figure keeps its place: scaled about its centre, which stays put.
        double ox = fromSketch ? 0 : cx, oy = fromSketch ? 0 : cy, oz = fromSketch ? 0 : cz;
        double[] p = mesh.positions();
        for (int i = 0; i < p.length; i += 3) {
            p[i] = ox + s * (p[i] - cx);
            p[i + 1] = oy + s * (p[i + 1] - cy);
            p[i + 2] = oz + s * (p[i + 2] - cz);
        }
        return mesh.withPositions(p);
    }

    /** The factor {@link #place} scales by: 1 for NaN (keep the size) or an empty or flat-to-a-point figure. */
    public static double scale(TriangleMesh mesh, double size) {
        double longest = longestSide(mesh);
        return Double.isNaN(size) || longest == 0 ? 1 : size / longest;
    }

    /** The longest side of the mesh's bounding box. */
    public static double longestSide(TriangleMesh mesh) {
        double[] b = mesh.bounds();
        return Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2]));
    }
}
