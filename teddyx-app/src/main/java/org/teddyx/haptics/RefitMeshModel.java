package org.teddyx.haptics;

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
    private final OdeChunk[] chunks;
    private final int[] triangleOfKey;
    private final BoxTree tree;
    private final int[] stack = new int[64];
    private final int[] hits;
    private final Object lineage;

    /**
     * @param chunks the chunks, their triangles named by keys
     * @param boxes per chunk, its box in the mesh's frame (min xyz, max xyz)
     * @param triangleOfKey per key, its triangle in {@code mesh}; kept, not copied
     */
    RefitMeshModel(TriangleMesh mesh, Sidedness sidedness, double[] frame, OdeChunk[] chunks,
            double[] boxes, int[] triangleOfKey, Object lineage) {
        super(mesh, sidedness, frame);
        this.lineage = lineage;
        this.chunks = chunks;
        this.triangleOfKey = triangleOfKey;
        this.tree = new BoxTree(boxes, chunks.length);
        this.hits = new int[chunks.length];
    }

    @Override
    void collideSphere(double x, double y, double z, double r, Contacts out) {
        int n = tree.query(x, y, z, r, stack, hits);
        for (int i = 0; i < n; i++) {
            OdeChunk c = chunks[hits[i]];
            collideGeom(c.geom(), c.triangles(), triangleOfKey, out);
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
    int[] faceOfKey() {
        return triangleOfKey;
    }

    @Override
    int odeCollide(double x, double y, double z, double r) {
        int n = tree.query(x, y, z, r, stack, hits), contacts = 0;
        for (int i = 0; i < n; i++) {
            contacts += org.ode4j.ode.OdeHelper.collide(chunks[hits[i]].geom(), sphere, CONTACTS_PER_COLLIDE, buffer);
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
