package org.teddyx.haptics;

import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;
import org.teddyx.haptics.collision.OdeChunk;

/**
 * ode4j trimeshes for the leaders {@link ForceShapingFaces} hands ode4j: one of all a tick's
 * leaders ({@link #together}), kept while the leaders stay the same, and ones of a single
 * triangle each ({@link #of}), for the leaders that call did not report (their contacts merged
 * into another leader's) and for ticks with more leaders than one call takes. The
 * cursor moves a fraction of a triangle per tick, so the leaders of one tick are mostly those of
 * the last: each one-triangle trimesh is built once (a trimesh costs GIMPACT some microseconds and
 * kilobytes to set up) and collided tick after tick, and the least recently used gives way when a
 * new one is needed. A triangle is named by its chunk and its index there; the chunk's floats are
 * the trimesh's, so its contact is the one the chunk's own trimesh would give. Servo thread only.
 */
final class LeaderTrimeshes {
    /** Trimeshes kept: a few ticks' worth of leaders on a rough surface. */
    static final int CAPACITY = 32;
    private static final int[] ONE_TRIANGLE = {0, 1, 2};

    private final OdeChunk[] chunk = new OdeChunk[CAPACITY];
    private final int[] index = new int[CAPACITY];
    private final DTriMesh[] geom = new DTriMesh[CAPACITY];
    private final DTriMeshData[] data = new DTriMeshData[CAPACITY];
    private final long[] used = new long[CAPACITY];
    private long clock;
    private long builds;
    /** The leaders of a tick on one trimesh ({@link #together}), and which they are. */
    private DTriMesh together;
    private DTriMeshData togetherData;
    private final OdeChunk[] togetherChunk = new OdeChunk[ForceShapingFaces.MAX_KEPT];
    private final int[] togetherIndex = new int[ForceShapingFaces.MAX_KEPT];
    private int togetherCount;

    /** The trimesh of triangle {@code i} of {@code c}, built if it is not kept. */
    DTriMesh of(OdeChunk c, int i) {
        clock++;
        int slot = -1;
        for (int k = 0; k < CAPACITY; k++) {
            if (geom[k] != null && chunk[k] == c && index[k] == i) {
                used[k] = clock;
                return geom[k];
            }
            if (slot < 0 || (geom[slot] != null && (geom[k] == null || used[k] < used[slot]))) {
                slot = k; // a free slot, else the least recently used
            }
        }
        if (geom[slot] != null) {
            geom[slot].destroy();
            data[slot].destroy();
        }
        float[] v = new float[9];
        copyTriangle(c, i, v, 0);
        data[slot] = OdeHelper.createTriMeshData();
        data[slot].build(v, ONE_TRIANGLE);
        geom[slot] = OdeHelper.createTriMesh(null, data[slot], null, null, null);
        chunk[slot] = c;
        index[slot] = i;
        used[slot] = clock;
        builds++;
        return geom[slot];
    }

    /**
     * One trimesh of triangles {@code index[i]} of {@code chunks[i]}, {@code i < k}, in that order
     * (triangle {@code i} of the trimesh): the leaders of a tick collided in one call. Kept while
     * the same triangles are asked for in the same order.
     */
    DTriMesh together(OdeChunk[] chunks, int[] index, int k) {
        boolean same = together != null && togetherCount == k;
        for (int i = 0; i < k && same; i++) {
            same = togetherChunk[i] == chunks[i] && togetherIndex[i] == index[i];
        }
        if (same) {
            return together;
        }
        if (together != null) {
            together.destroy();
            togetherData.destroy();
        }
        float[] v = new float[9 * k];
        int[] corners = new int[3 * k];
        for (int i = 0; i < k; i++) {
            copyTriangle(chunks[i], index[i], v, 9 * i);
            for (int corner = 0; corner < 3; corner++) {
                corners[3 * i + corner] = 3 * i + corner;
            }
            togetherChunk[i] = chunks[i];
            togetherIndex[i] = index[i];
        }
        togetherCount = k;
        togetherData = OdeHelper.createTriMeshData();
        togetherData.build(v, corners);
        together = OdeHelper.createTriMesh(null, togetherData, null, null, null);
        builds++;
        return together;
    }

    /** Copies the corners of triangle {@code i} of {@code c}, nine floats, into {@code into[at..]}. */
    private static void copyTriangle(OdeChunk c, int i, float[] into, int at) {
        float[] v = c.vertices();
        int[] corners = c.corners();
        for (int corner = 0; corner < 3; corner++) {
            System.arraycopy(v, 3 * corners[3 * i + corner], into, at + 3 * corner, 3);
        }
    }

    /** Trimeshes built so far. */
    long builds() {
        return builds;
    }
}
