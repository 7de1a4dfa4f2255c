package org.teddyx.mesh.io;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.io.InputLimits;
import org.teddyx.mesh.TriangleMesh;

/**
 * Opens a mesh file of any format TeddyX reads, by its extension: {@code .ply} and {@code .stl}
 * by their readers, anything else as OBJ (as before there were others).
 */
public final class MeshFiles {
    private MeshFiles() {}

    /**
     * The mesh in {@code path}; the file's own normals come only from an OBJ (a PLY or STL figure
     * gets computed ones).
     *
     * @throws MeshFormatException naming where the file is corrupt
     * @throws org.teddyx.io.InputFileException when it cannot be read or is too large
     */
    public static ObjModel read(Path path) throws IOException {
        ObjModel model = switch (MeshFormat.ofFile(path, MeshFormat.OBJ)) {
            case PLY -> new ObjModel(PlyReader.read(path), null);
            case STL -> new ObjModel(StlReader.read(path), null);
            case OBJ -> ObjReader.read(path);
        };
        requireWorkableSize(model.mesh(), path.getFileName().toString());
        return model;
    }

    /**
     * Refuses a mesh too small to work on, or too small beside its distance from the origin
     * ({@link InputLimits#extentProblem}): each reader checks its numbers one by one, this the
     * figure they make.
     */
    static void requireWorkableSize(TriangleMesh mesh, String source) throws MeshFormatException {
        if (mesh.vertexCount() == 0) {
            return;
        }
        double[] box = mesh.bounds();
        double extent = Math.max(box[3] - box[0], Math.max(box[4] - box[1], box[5] - box[2])), distance = 0;
        for (double b : box) {
            distance = Math.max(distance, Math.abs(b));
        }
        String problem = InputLimits.extentProblem(extent, distance);
        if (problem != null) {
            throw MeshFormatException.at(source, "", "the figure is not workable: " + problem);
        }
    }
}
