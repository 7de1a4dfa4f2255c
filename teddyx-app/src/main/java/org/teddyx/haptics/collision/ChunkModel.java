package org.teddyx.haptics.collision;

import org.ode4j.ode.OdeHelper;
import org.teddyx.mesh.TriangleMesh;

/**
 * A mesh as many small ode4j trimeshes ({@link OdeChunk}) behind a tree of boxes of our own.
 * GIMPACT's sphere query tests the box of every triangle of a trimesh, so one trimesh costs time
 * in proportion to the whole mesh on every tick; here the tree finds the few chunks whose boxes
 * meet the cursor's sphere, and ode4j's {@code collide} runs on each of them, so ode4j still
 * produces every contact. {@code haptics.ForceShapingFaces} reads the chunks' floats to pick the few
 * triangles worth colliding at all.
 */
public abstract class ChunkModel extends CollisionModel {
    private final ChunkIndex index;
    private final OdeChunk[] chunks;
    private final int[] stack = new int[64];
    private final int[] hits;
    /** Every chunk's {@link ChunkBounds}, side by side in the chunks' order. */
    private final double[] bounds;

    ChunkModel(TriangleMesh mesh, Sidedness sidedness, double[] frame, ChunkIndex index, OdeChunk[] chunks) {
        super(mesh, sidedness, frame);
        this.index = index;
        this.chunks = chunks;
        this.hits = new int[chunks.length];
        this.bounds = new double[ChunkBounds.STRIDE * chunks.length];
        for (int k = 0; k < chunks.length; k++) {
            System.arraycopy(chunks[k].bounds(), 0, bounds, ChunkBounds.STRIDE * k, ChunkBounds.STRIDE);
        }
    }

    /**
     * Finds the chunks whose boxes meet the sphere of radius {@code r} at (x, y, z), mesh frame,
     * and returns their number; {@link #hitChunk} then gives each one. Servo thread only.
     */
    public final int chunksNear(double x, double y, double z, double r) {
        return index.query(x, y, z, r, stack, hits);
    }

    /** The {@code i}th chunk the last {@link #chunksNear} found. */
    public final OdeChunk hitChunk(int i) {
        return chunks[hits[i]];
    }

    /** The {@code i}th chunk the last {@link #chunksNear} found, as its index in the model ({@link #chunk}). */
    public final int hitIndex(int i) {
        return hits[i];
    }

    /**
     * Every chunk's {@link ChunkBounds}, {@link ChunkBounds#STRIDE} doubles each, chunk {@code k}'s
     * from {@code STRIDE * k}: one array, so that a search reads the bounds of the chunks near the
     * cursor from one stretch of memory. Not to be written.
     */
    public final double[] chunkBounds() {
        return bounds;
    }

    /** Chunk {@code k} of the model, {@code 0 <= k < }{@link #geomCount()}. */
    public final OdeChunk chunk(int k) {
        return chunks[k];
    }

    /** Per key of {@link OdeChunk#triangles()}, its face of {@link #mesh()}; null when the keys are the faces. */
    public int[] faceOfKey() {
        return null;
    }

    @Override
    protected final void collideSphere(double x, double y, double z, double r, Contacts out) {
        int n = chunksNear(x, y, z, r);
        for (int i = 0; i < n; i++) {
            OdeChunk c = hitChunk(i);
            collideGeom(c.geom(), c.triangles(), faceOfKey(), out);
        }
    }

    @Override
    protected final int odeCollide(double x, double y, double z, double r) {
        int n = chunksNear(x, y, z, r), contacts = 0;
        for (int i = 0; i < n; i++) {
            contacts += OdeHelper.collide(hitChunk(i).geom(), sphere, CONTACTS_PER_COLLIDE, buffer);
        }
        return contacts;
    }

    @Override
    public final int geomCount() {
        return chunks.length;
    }
}
