package org.teddyx.haptics;

import java.util.Arrays;
import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;
import org.teddyx.mesh.TriangleMesh;

/**
 * The mesh as many small ode4j trimeshes behind a {@link ChunkTree}. GIMPACT's sphere query tests
 * the box of every triangle of a trimesh, so one trimesh costs time in proportion to the whole
 * mesh on every tick; here our tree finds the few chunks whose boxes meet the sphere's, and
 * ode4j's {@code collide} runs on each of them, so ode4j still produces every contact.
 */
final class ChunkedMeshModel extends CollisionModel {
    /** Small enough that GIMPACT's box scan is cheap, large enough that per-call overhead is not. */
    static final int DEFAULT_CHUNK_TRIANGLES = 64;

    private final ChunkTree tree;
    private final DTriMesh[] chunks;
    private final int[][] faceMaps;
    private final int[] stack = new int[64];
    private final int[] hits;

    ChunkedMeshModel(TriangleMesh mesh, int chunkTriangles) {
        super(mesh);
        tree = ChunkTree.build(mesh, chunkTriangles);
        int leaves = tree.leafCount();
        chunks = new DTriMesh[leaves];
        faceMaps = new int[leaves][];
        hits = new int[leaves];
        int[] local = new int[mesh.vertexCount()];
        Arrays.fill(local, -1);
        for (int k = 0; k < leaves; k++) {
            int lo = tree.leafStart[k], hi = tree.leafStart[k + 1];
            int[] faces = Arrays.copyOfRange(tree.order, lo, hi);
            int[] indices = new int[3 * faces.length];
            int[] used = new int[3 * faces.length];
            int vertices = 0;
            for (int i = 0; i < faces.length; i++) {
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(faces[i], c);
                    if (local[v] < 0) {
                        local[v] = vertices;
                        used[vertices++] = v;
                    }
                    indices[3 * i + c] = local[v];
                }
            }
            float[] positions = odePositions(used, vertices);
            for (int i = 0; i < vertices; i++) {
                local[used[i]] = -1;
            }
            DTriMeshData data = OdeHelper.createTriMeshData();
            data.build(positions, indices);
            chunks[k] = OdeHelper.createTriMesh(null, data, null, null, null);
            faceMaps[k] = faces;
        }
    }

    @Override
    void collideSphere(double x, double y, double z, double r, Contacts out) {
        int n = tree.query(x - r, y - r, z - r, x + r, y + r, z + r, stack, hits);
        for (int i = 0; i < n; i++) {
            collideGeom(chunks[hits[i]], faceMaps[hits[i]], out);
        }
    }

    @Override
    int odeCollide(double x, double y, double z, double r) {
        int n = tree.query(x - r, y - r, z - r, x + r, y + r, z + r, stack, hits), contacts = 0;
        for (int i = 0; i < n; i++) {
            contacts += OdeHelper.collide(chunks[hits[i]], sphere, CONTACTS_PER_COLLIDE, buffer);
        }
        return contacts;
    }

    @Override
    public int geomCount() {
        return chunks.length;
    }
}
