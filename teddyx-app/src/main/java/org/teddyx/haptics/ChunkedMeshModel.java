package org.teddyx.haptics;

import java.util.Arrays;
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
    private final OdeChunk[] chunks;
    private final int[] stack = new int[64];
    private final int[] hits;

    ChunkedMeshModel(TriangleMesh mesh, int chunkTriangles) {
        super(mesh);
        tree = ChunkTree.build(mesh, chunkTriangles);
        int leaves = tree.leafCount();
        chunks = new OdeChunk[leaves];
        hits = new int[leaves];
        OdeChunk.Builder builder = new OdeChunk.Builder();
        double[] frame = frame();
        for (int k = 0; k < leaves; k++) {
            int lo = tree.leafStart[k], hi = tree.leafStart[k + 1];
            chunks[k] = builder.build(mesh, frame, Arrays.copyOfRange(tree.order, lo, hi), hi - lo, null);
        }
    }

    @Override
    void collideSphere(double x, double y, double z, double r, Contacts out) {
        int n = tree.query(x, y, z, r, stack, hits);
        for (int i = 0; i < n; i++) {
            OdeChunk c = chunks[hits[i]];
            collideGeom(c.geom(), c.triangles(), out);
        }
    }

    @Override
    boolean hasChunks() {
        return true;
    }

    @Override
    int chunksNear(double x, double y, double z, double r) {
        return tree.query(x, y, z, r, stack, hits);
    }

    @Override
    OdeChunk hitChunk(int i) {
        return chunks[hits[i]];
    }

    @Override
    int odeCollide(double x, double y, double z, double r) {
        int n = tree.query(x, y, z, r, stack, hits), contacts = 0;
        for (int i = 0; i < n; i++) {
            contacts += OdeHelper.collide(chunks[hits[i]].geom(), sphere, CONTACTS_PER_COLLIDE, buffer);
        }
        return contacts;
    }

    @Override
    public int geomCount() {
        return chunks.length;
    }
}
