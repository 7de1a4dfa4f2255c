package org.teddyx.haptics.collision;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.haptics.Collider;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * Keeps the haptic model of a mesh that is being sculpted in step with it, off the servo thread:
 * each {@link #refit} rebuilds only the ode4j chunks holding triangles the edit changed, shares
 * every other chunk with the previous model, and returns a new {@link CollisionModel} to hand to
 * {@link Collider#setModel}, which swaps it in atomically at the start of a tick. A whole
 * chunked model of 100k triangles takes a good part of a second to build; a refit after one
 * sculpting step takes about a millisecond.
 *
 * <p>Triangles are named by keys that stay put while the mesh is edited (the sculpture's triangle
 * slots); each refit says, per key, where that triangle sits in the new mesh, and which keys
 * changed (moved corners, new, or gone). New triangles join the nearest chunk; a chunk that grows
 * past the contacts ode4j returns per call is split in two along its longest axis.
 *
 * <p>Used from one thread at a time (the sculpting worker's).
 */
public final class ModelRefitter {
    /** Triangles per chunk when built; see {@link ChunkedMeshModel#DEFAULT_CHUNK_TRIANGLES}. */
    static final int CHUNK_TRIANGLES = ChunkedMeshModel.DEFAULT_CHUNK_TRIANGLES;
    /**
     * The frame makes the figure's median edge this many ode4j units (a plain model makes it one):
     * GIMPACT works in floats and finds triangles degenerate when their squared cross product is
     * below 1e-7, and sculpted detail can be much finer than the figure it started from. At four
     * units, triangles down to a fiftieth of the original edge stay well clear of that.
     */
    static final double FRAME_EDGE_UNITS = 4;
    /** Rebuilt triangles whose mean edge is below this many ode4j units start a new frame scaled to them. */
    static final double SMALLEST_MEAN_EDGE = 0.1;

    private static final class Chunk {
        int[] keys = new int[CHUNK_TRIANGLES];
        int size;
        OdeChunk built;
        final double[] box = new double[6];
        boolean dirty = true;

        void add(int key) {
            if (size == keys.length) {
                keys = Arrays.copyOf(keys, 2 * size);
            }
            keys[size++] = key;
        }

        void remove(int key) {
            for (int i = 0; i < size; i++) {
                if (keys[i] == key) {
                    keys[i] = keys[--size];
                    return;
                }
            }
        }
    }

    private final Sidedness sidedness;
    private double[] frame;
    private final List<Chunk> chunks = new ArrayList<>();
    private int[] chunkOfKey = new int[0];
    private final OdeChunk.Builder builder = new OdeChunk.Builder();
    /** A triangle's centroid, for {@link #nearestChunk}. */
    private final double[] triangleCentroid = new double[3];
    private CollisionModel current;
    private int lastRebuilt;
    private double edgeSum;
    private int edgeCount;

    /**
     * Builds the first model.
     *
     * @param triangleOfKey per key, its triangle in {@code mesh}, or -1
     */
    public ModelRefitter(TriangleMesh mesh, int[] triangleOfKey) {
        this.sidedness = Sidedness.of(mesh);
        double[] f = CollisionModel.odeFrame(mesh);
        f[3] *= FRAME_EDGE_UNITS;
        rebuildAll(mesh, triangleOfKey, f);
    }

    /** The newest model. */
    public CollisionModel model() {
        return current;
    }

    /** Chunks rebuilt by the last refit (all of them after a full build). */
    public int lastRebuiltChunks() {
        return lastRebuilt;
    }

    public int chunkCount() {
        return chunks.size();
    }

    /**
     * The model of the edited mesh.
     *
     * @param triangleOfKey per key, its triangle in {@code mesh}, or -1 (kept by the model: do not change it afterwards)
     * @param changedKeys the keys whose triangle moved, appeared or vanished since the last call
     */
    public CollisionModel refit(TriangleMesh mesh, int[] triangleOfKey, int[] changedKeys) {
        if (triangleOfKey.length > chunkOfKey.length) {
            int old = chunkOfKey.length;
            chunkOfKey = Arrays.copyOf(chunkOfKey, Math.max(triangleOfKey.length, 2 * old));
            Arrays.fill(chunkOfKey, old, chunkOfKey.length, -1);
        }
        for (int key : changedKeys) {
            int c = key < chunkOfKey.length ? chunkOfKey[key] : -1;
            boolean live = key < triangleOfKey.length && triangleOfKey[key] >= 0;
            if (c >= 0) {
                chunks.get(c).dirty = true;
                if (!live) {
                    chunks.get(c).remove(key);
                    chunkOfKey[key] = -1;
                }
            } else if (live) {
                int nearest = nearestChunk(mesh, triangleOfKey[key]);
                chunks.get(nearest).add(key);
                chunks.get(nearest).dirty = true;
                chunkOfKey[key] = nearest;
            }
        }
        splitOversized(mesh, triangleOfKey);
        dropEmpty();
        edgeSum = 0;
        edgeCount = 0;
        int rebuilt = buildDirty(mesh, triangleOfKey);
        double meanEdge = edgeCount > 0 ? edgeSum / edgeCount : Double.POSITIVE_INFINITY;
        if (meanEdge < SMALLEST_MEAN_EDGE) {
            double[] f = frame.clone();
            f[3] *= FRAME_EDGE_UNITS / meanEdge;
            rebuildAll(mesh, triangleOfKey, f);
            return current;
        }
        lastRebuilt = rebuilt;
        current = publish(mesh, triangleOfKey);
        return current;
    }

    private void rebuildAll(TriangleMesh mesh, int[] triangleOfKey, double[] newFrame) {
        frame = newFrame;
        chunks.clear();
        int[] keyOfTriangle = new int[mesh.triangleCount()];
        Arrays.fill(keyOfTriangle, -1);
        for (int k = 0; k < triangleOfKey.length; k++) {
            if (triangleOfKey[k] >= 0) {
                keyOfTriangle[triangleOfKey[k]] = k;
            }
        }
        chunkOfKey = new int[Math.max(triangleOfKey.length, 1)];
        Arrays.fill(chunkOfKey, -1);
        ChunkTree tree = ChunkTree.build(mesh, CHUNK_TRIANGLES);
        for (int leaf = 0; leaf < tree.leafCount(); leaf++) {
            Chunk c = new Chunk();
            for (int i = tree.leafStart[leaf]; i < tree.leafStart[leaf + 1]; i++) {
                int key = keyOfTriangle[tree.order[i]];
                if (key < 0) {
                    throw new IllegalArgumentException("triangle " + tree.order[i] + " has no key");
                }
                c.add(key);
                chunkOfKey[key] = chunks.size();
            }
            chunks.add(c);
        }
        lastRebuilt = buildDirty(mesh, triangleOfKey);
        current = publish(mesh, triangleOfKey);
    }

    private CollisionModel publish(TriangleMesh mesh, int[] triangleOfKey) {
        int n = chunks.size();
        OdeChunk[] built = new OdeChunk[n];
        double[] boxes = new double[6 * n];
        for (int i = 0; i < n; i++) {
            Chunk c = chunks.get(i);
            built[i] = c.built;
            System.arraycopy(c.box, 0, boxes, 6 * i, 6);
        }
        return new RefitMeshModel(mesh, sidedness, frame, built, boxes, triangleOfKey, this);
    }

    /** The chunk whose box is nearest the triangle's centroid (0 inside it); the smaller one on a tie. */
    private int nearestChunk(TriangleMesh mesh, int t) {
        mesh.centroid(t, triangleCentroid, 0);
        double cx = triangleCentroid[0], cy = triangleCentroid[1], cz = triangleCentroid[2];
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < chunks.size(); i++) {
            Chunk ch = chunks.get(i);
            if (ch.size == 0) {
                continue;
            }
            double[] b = ch.box;
            double dx = Math.max(0, Math.max(b[0] - cx, cx - b[3]));
            double dy = Math.max(0, Math.max(b[1] - cy, cy - b[4]));
            double dz = Math.max(0, Math.max(b[2] - cz, cz - b[5]));
            double d = Vec3.lengthSquared(dx, dy, dz);
            if (d < bestD || (d == bestD && ch.size < chunks.get(best).size)) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    private void splitOversized(TriangleMesh mesh, int[] triangleOfKey) {
        for (int i = 0; i < chunks.size(); i++) {
            Chunk c = chunks.get(i);
            // ode4j returns at most CONTACTS_PER_COLLIDE contacts per trimesh: a chunk must not
            // hold more triangles than that, or a deep press would lose contacts.
            if (c.size <= CollisionModel.CONTACTS_PER_COLLIDE) {
                continue;
            }
            double[] centroid = new double[3 * c.size];
            double[] min = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
            double[] max = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            for (int j = 0; j < c.size; j++) {
                mesh.centroid(triangleOfKey[c.keys[j]], centroid, 3 * j);
                for (int k = 0; k < 3; k++) {
                    min[k] = Math.min(min[k], centroid[3 * j + k]);
                    max[k] = Math.max(max[k], centroid[3 * j + k]);
                }
            }
            int axis = 0;
            for (int k = 1; k < 3; k++) {
                if (max[k] - min[k] > max[axis] - min[axis]) {
                    axis = k;
                }
            }
            Integer[] idx = new Integer[c.size];
            for (int j = 0; j < c.size; j++) {
                idx[j] = j;
            }
            final int ax = axis;
            Arrays.sort(idx, (p, q) -> Double.compare(centroid[3 * p + ax], centroid[3 * q + ax]));
            int[] keys = Arrays.copyOf(c.keys, c.size);
            Chunk lower = new Chunk(), upper = new Chunk();
            for (int j = 0; j < keys.length; j++) {
                (j < keys.length / 2 ? lower : upper).add(keys[idx[j]]);
            }
            chunks.set(i, lower);
            chunks.add(upper);
            for (int j = 0; j < lower.size; j++) {
                chunkOfKey[lower.keys[j]] = i;
            }
            for (int j = 0; j < upper.size; j++) {
                chunkOfKey[upper.keys[j]] = chunks.size() - 1;
            }
            i--; // either half may still be too big
        }
    }

    private void dropEmpty() {
        boolean any = false;
        for (Chunk c : chunks) {
            any |= c.size == 0;
        }
        if (!any) {
            return;
        }
        chunks.removeIf(c -> c.size == 0);
        for (int i = 0; i < chunks.size(); i++) {
            Chunk c = chunks.get(i);
            for (int j = 0; j < c.size; j++) {
                chunkOfKey[c.keys[j]] = i;
            }
        }
    }

    private int buildDirty(TriangleMesh mesh, int[] triangleOfKey) {
        int rebuilt = 0;
        for (Chunk c : chunks) {
            if (c.dirty) {
                build(c, mesh, triangleOfKey);
                c.dirty = false;
                rebuilt++;
            }
        }
        return rebuilt;
    }

    private void build(Chunk c, TriangleMesh mesh, int[] triangleOfKey) {
        double[] b = c.box;
        b[0] = b[1] = b[2] = Double.POSITIVE_INFINITY;
        b[3] = b[4] = b[5] = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < c.size; i++) {
            int t = triangleOfKey[c.keys[i]];
            for (int corner = 0; corner < 3; corner++) {
                int v = mesh.corner(t, corner);
                b[0] = Math.min(b[0], mesh.x(v));
                b[1] = Math.min(b[1], mesh.y(v));
                b[2] = Math.min(b[2], mesh.z(v));
                b[3] = Math.max(b[3], mesh.x(v));
                b[4] = Math.max(b[4], mesh.y(v));
                b[5] = Math.max(b[5], mesh.z(v));
                int w = mesh.corner(t, (corner + 1) % 3);
                double dx = mesh.x(w) - mesh.x(v), dy = mesh.y(w) - mesh.y(v), dz = mesh.z(w) - mesh.z(v);
                edgeSum += Vec3.length(dx, dy, dz) * frame[3];
                edgeCount++;
            }
        }
        c.built = builder.build(mesh, frame, c.keys, c.size, triangleOfKey);
    }
}
