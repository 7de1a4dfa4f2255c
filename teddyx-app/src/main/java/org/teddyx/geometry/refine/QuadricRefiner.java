package org.teddyx.geometry.refine;

import java.util.function.IntConsumer;
import java.util.stream.IntStream;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.TriangleMesh;

/**
 * Refines a mesh on local quadric surfaces (thesis Section III, the Skin idea of Teddy): a
 * quadric is fitted around each vertex to its gathered neighbours, and every pass relaxes each
 * vertex towards evenly spaced neighbours and projects it back onto its quadric (see
 * {@code VertexUpdate}), so the triangles become more nearly equilateral while the surface, its
 * volume and its sharp edges stay. The connectivity never changes: a closed manifold stays one.
 *
 * <p>The sharp edges and the quadrics come from the mesh as a refinement finds it and hold for
 * all its passes. A pass reads the positions as they were at its start and writes all new ones at
 * its end (Jacobi order), so the result does not depend on the order of the vertices or on how
 * many threads a global pass runs on.
 *
 * <p>Use the static {@link #refine(TriangleMesh, RefineOptions)} for a whole figure; keep an
 * instance to refine small vertex sets again and again (what one sculpting step touches), so its
 * workspace is reused: the normals, computed only where the vertices ask for them and each once
 * per pass, and the quadrics, refitted in place. Once that workspace has grown to the mesh and
 * the vertex set, a local refinement allocates nothing.
 */
public final class QuadricRefiner {
    private final RefineOptions options;
    private final VertexUpdate update;
    private final SurfaceNormals normals = SurfaceNormals.lazy();
    private double[] buffer = new double[3 * 256];
    private Quadric[] quadrics = new Quadric[2 * 256];

    public QuadricRefiner(RefineOptions options) {
        this.options = options;
        this.update = new VertexUpdate(options);
    }

    /** Refines a closed manifold figure: {@code options.iterations()} passes over all its vertices. */
    public static TriangleMesh refine(TriangleMesh mesh, RefineOptions options) {
        HalfEdgeMesh m = HalfEdgeMesh.of(mesh);
        refine(m, options);
        return m.toTriangleMesh();
    }

    /**
     * Refines {@code mesh} in place: finds its sharp edges, fits the quadrics, runs the passes.
     *
     * @return the sharp edges it kept
     */
    public static SharpEdges refine(HalfEdgeMesh mesh, RefineOptions options) {
        SharpEdges sharp = SharpEdges.detect(mesh, options.sharpAngle());
        refine(mesh, sharp, options, pass -> { });
        return sharp;
    }

    /**
     * Refines every vertex of {@code mesh} in place with the given sharp edges, on all cores,
     * calling {@code afterPass} with the pass number (from 0) after each pass.
     */
    public static void refine(HalfEdgeMesh mesh, SharpEdges sharp, RefineOptions options, IntConsumer afterPass) {
        int slots = mesh.vertexSlots();
        ThreadLocal<VertexUpdate> workspace = ThreadLocal.withInitial(() -> new VertexUpdate(options));
        double[] start = mesh.copyPositions();
        SurfaceNormals startNormals = SurfaceNormals.of(mesh, start, sharp);
        Quadric[] quadrics = new Quadric[2 * slots];
        IntStream.range(0, slots).parallel().forEach(v -> {
            if (!mesh.isVertexDeleted(v)) {
                workspace.get().fit(mesh, start, startNormals, sharp, v, quadrics, v);
            }
        });
        for (int k = 0; k < options.iterations(); k++) {
            double[] xyz = k == 0 ? start : mesh.copyPositions();
            SurfaceNormals passNormals = k == 0 ? startNormals : SurfaceNormals.of(mesh, xyz, sharp);
            double[] out = xyz.clone();
            IntStream.range(0, slots).parallel().forEach(v -> {
                if (!mesh.isVertexDeleted(v)) {
                    workspace.get().move(mesh, xyz, passNormals, sharp, v, quadrics[2 * v], quadrics[2 * v + 1], out, v);
                }
            });
            mesh.setPositions(out);
            afterPass.accept(k);
        }
    }

    /**
     * Refines only {@code vertices} of {@code mesh}, in place, by {@code iterations()} passes
     * over them; the rest of the mesh holds still and serves as their neighbourhood.
     *
     * @param sharp the mesh's sharp edges, e.g. from {@link SharpEdges#detect}, kept up to date by the caller
     */
    public void refineLocal(HalfEdgeMesh mesh, int[] vertices, SharpEdges sharp) {
        if (buffer.length < 3 * vertices.length) {
            buffer = new double[3 * vertices.length];
            quadrics = new Quadric[2 * vertices.length];
        }
        double[] xyz = mesh.positionArray();
        normals.reset(mesh, xyz, sharp);
        for (int i = 0; i < vertices.length; i++) {
            update.fit(mesh, xyz, normals, sharp, vertices[i], quadrics, i);
        }
        for (int k = 0; k < options.iterations(); k++) {
            for (int i = 0; i < vertices.length; i++) {
                int v = vertices[i];
                System.arraycopy(xyz, 3 * v, buffer, 3 * i, 3);
                update.move(mesh, xyz, normals, sharp, v, quadrics[2 * i], quadrics[2 * i + 1], buffer, i);
            }
            for (int i = 0; i < vertices.length; i++) {
                mesh.setPosition(vertices[i], buffer[3 * i], buffer[3 * i + 1], buffer[3 * i + 2]);
            }
            normals.reset(mesh, xyz, sharp);
        }
    }
}
