package org.teddyx.haptics;

import org.ode4j.ode.DTriMesh;
import org.teddyx.mesh.TriangleMesh;

/**
 * One state of a mesh being edited, as the servo thread feels it: small ode4j trimeshes (chunks)
 * behind a {@link BoxTree}, as in {@link ChunkedMeshModel}, except that each chunk names its
 * triangles by stable keys (the editor's triangle slots) and a per-model table turns keys into
 * this state's triangle indices. So the chunks an edit did not reach are shared, untouched, with
 * the previous state, and {@link ModelRefitter} only rebuilds the few it did. Made off the servo
 * thread and never changed afterwards.
 */
final class RefitMeshModel extends CollisionModel {
    private final DTriMesh[] chunks;
    private final int[][] chunkKeys;
    private final int[] triangleOfKey;
    private final BoxTree tree;
    private final int[] stack = new int[64];
    private final int[] hits;
    private final Object lineage;

    /**
     * @param chunkKeys per chunk, the key of each of its ode4j triangles
     * @param boxes per chunk, its box in the mesh's frame (min xyz, max xyz)
     * @param triangleOfKey per key, its triangle in {@code mesh}; kept, not copied
     */
    RefitMeshModel(TriangleMesh mesh, Sidedness sidedness, double[] frame, DTriMesh[] chunks, int[][] chunkKeys,
            double[] boxes, int[] triangleOfKey, Object lineage) {
        super(mesh, sidedness, frame);
        this.lineage = lineage;
        this.chunks = chunks;
        this.chunkKeys = chunkKeys;
        this.triangleOfKey = triangleOfKey;
        this.tree = new BoxTree(boxes, chunks.length);
        this.hits = new int[chunks.length];
    }

    @Override
    void collideSphere(double x, double y, double z, double r, Contacts out) {
        int n = tree.query(x - r, y - r, z - r, x + r, y + r, z + r, stack, hits);
        for (int i = 0; i < n; i++) {
            collideGeom(chunks[hits[i]], chunkKeys[hits[i]], triangleOfKey, out);
        }
    }

    @Override
    int odeCollide(double x, double y, double z, double r) {
        int n = tree.query(x - r, y - r, z - r, x + r, y + r, z + r, stack, hits), contacts = 0;
        for (int i = 0; i < n; i++) {
            contacts += org.ode4j.ode.OdeHelper.collide(chunks[hits[i]], sphere, CONTACTS_PER_COLLIDE, buffer);
        }
        return contacts;
    }

    @Override
    Object lineage() {
        return lineage;
    }

    @Override
    public int geomCount() {
        return chunks.length;
    }
}
