package org.teddyx.haptics;

import java.util.Arrays;
import org.teddyx.haptics.collision.ChunkBounds;
import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.haptics.collision.GimpactDepth;
import org.teddyx.haptics.collision.OdeChunk;
import org.teddyx.haptics.collision.Sidedness;
import org.teddyx.mesh.Vec3;

/**
 * The thesis's filter run ahead of ode4j's narrow phase: it picks the triangles under the tool
 * sphere that lead the groups of parallel face normals, and ode4j collides the sphere with those
 * alone.
 *
 * <p>The filter ({@link FaceNormalFilter}) keeps of each group of parallel face normals only the
 * deepest contact: every other contact ode4j reports is computed and then dropped. Under a 5 mm
 * cursor pressed 1 mm into a figure of 100k triangles that is some 500 to 1000 contacts a tick,
 * at about a microsecond and a kilobyte of garbage each inside GIMPACT. So this class finds the
 * leaders itself. It measures a triangle's depth as GIMPACT does ({@link GimpactDepth}: its
 * steps, on its very floats, in double) and orders triangles as the filter does (deeper first,
 * equal depths by face index). The greedy grouping follows: the first in that order among the
 * triangles not yet grouped leads a new group, which takes every ungrouped triangle within the
 * parallel angle of it. Upper bounds of the depth, for whole chunks ({@link ChunkBounds}), for
 * runs of 16 nearby triangles ({@link OdeChunk#subStart()}: their sphere and slab) and for single
 * triangles (their plane and sphere), spare bounding the runs, expanding them and measuring the
 * triangles that cannot come first; each search starts from the last tick's leaders; a cone
 * around each chunk's and each run's normals lets a whole chunk or run be grouped at once. The
 * leaders are those of the filter's order whatever order the runs are read in. ode4j then collides the sphere with the leaders, and its contacts give the
 * depths the force is made of; the filter, run on them, finds each in a group of its own.
 *
 * <p>So the force is the filter's over ode4j's contacts of every triangle, but for one thing:
 * where two triangles are within GIMPACT's float rounding (some 1e-5 ode4j units) as deep, this
 * measure and GIMPACT may order them differently, and the filter's greedy grouping can then come
 * out differently. The filter is discontinuous there in any case (a move of the cursor by that
 * rounding flips it); the force is the filter's for the order this measure sees.
 *
 * <p>The leaders are collided in one call, on one trimesh of them all ({@link LeaderTrimeshes},
 * kept while they stay the leaders, whatever order the filter ranks them in). GIMPACT computes
 * each triangle's contact on its own and then merges the contacts of one call whose points hash alike (two leaders along a shared crease,
 * keeping the shallower): so when the call reports one contact per leader they are the leaders'
 * own, and otherwise each leader is collided on a trimesh of its own, every group's contact
 * reported.
 *
 * <p>One-sided meshes only: on a two-sided mesh the filter takes each group's largest true overlap,
 * which members other than the leader can hold, so there every contact is collided
 * ({@link #collide} falls back to {@link CollisionModel#collide}). Servo thread only; allocates
 * nothing once its buffers have grown to the largest neighbourhood met (ode4j allocates inside
 * its calls).
 */
final class ForceShapingFaces {
    /** Groups kept at most: the contacts a Collider holds per tick. */
    static final int MAX_KEPT = 256;
    /**
     * Groups found pass by pass before the rest is sorted: each pass reads every candidate left,
     * so on a rough surface with many directions one sort is cheaper than more passes.
     */
    static final int PASSES_BEFORE_SORTING = 8;
    /** The last tick's leaders kept to start the next tick's search from. */
    static final int MAX_SEEDS = PASSES_BEFORE_SORTING;

    /** An {@link #order} not measured yet, and one out of the running (it does not touch). */
    private static final long UNMEASURED = Long.MAX_VALUE - 1, OUT = Long.MAX_VALUE;
    /** A run's {@code runState} before it is expanded, once expanded, and once nothing in it is left. */
    private static final int UNEXPANDED = -1, EXPANDED = 0, DEAD = -2;
    /** Candidate slots per run: a run's triangles at most ({@link OdeChunk#RUN}), one bit each in {@link #runMask}. */
    private static final int SLOTS = OdeChunk.RUN;

    private final double cosParallel, sinParallel;
    /**
     * The runs of triangles ({@link OdeChunk#subStart()}) whose bounding sphere the cursor
     * reaches: chunk, run there, and the order of an upper bound of their triangles' depths
     * ({@link #key}); {@code sortedRuns} lists those left (see {@link #inBoundOrder}). A run is expanded into
     * candidates only when its bound could beat the best depth so far ({@code runState}
     * {@link #UNEXPANDED} before, {@link #EXPANDED} after, {@link #DEAD} once all of it is grouped
     * or out of reach).
     */
    private OdeChunk[] runChunk = new OdeChunk[128];
    private int[] runIndex = new int[128], runState = new int[128], sortedRuns = new int[128];
    private long[] runBound = new long[128], byBound = new long[128];
    /**
     * Per run, its cone ({@link OdeChunk#subCones()}: axis, cosine, sine) copied side by side:
     * each new leader's group tests the cone of every run left, and reading them here spares a
     * trip through each run's chunk to its own array.
     */
    private double[] runCone = new double[5 * 128];
    /** The runs left ({@code sortedRuns}' length), and the run slots taken this tick. */
    private int runs, slots;
    /**
     * The chunks the cursor reaches whose runs are not bounded yet ({@link #findChunks}): their
     * place among the chunk tree's hits, and the order of an upper bound of their triangles' depths.
     */
    private int[] pendingChunk = new int[64];
    private long[] pendingBound = new long[64];
    private int pending;
    /**
     * Whether {@code sortedRuns} lists all the runs left in the order of their bounds. A pass
     * reads them in that order and stops at the first that cannot beat the best so far, so the
     * first pass, whose best starts at the last tick's leaders measured again, needs in order
     * only the few runs whose bound beats that: it reads no other (they come after them, and the
     * first of them stops it). The rest are sorted after its group has taken out most of them.
     * (The order only decides how soon a pass can stop: the leaders are the filter's in any.)
     */
    private boolean inBoundOrder;
    /**
     * The candidates: the triangles of an expanded run whose bounding sphere and plane the cursor
     * reaches and that no leader groups, as bits of the run's {@code runMask} (bit {@code i}: the
     * run's {@code i}th triangle), cleared as leaders group them or they are found not to touch.
     * Candidate {@code c = SLOTS * run + i} has its place in the filter's order, smaller first: the
     * depth's float bits (GIMPACT's precision) inverted; equal ones by face. {@code bound} is that
     * of an upper bound of its depth, cheap to have; {@code order} that of the depth itself once
     * measured ({@link #UNMEASURED} before, {@link #OUT} once found not to touch). Its normal, face
     * and corners are read from its chunk when needed.
     */
    private int[] runMask = new int[128];
    private long[] bound = new long[SLOTS * 128];
    private long[] order = new long[SLOTS * 128];
    private int count;
    /** The leaders: chunk, index there, face and normal (copied out of the candidates). */
    private final OdeChunk[] keptChunk = new OdeChunk[MAX_KEPT];
    private final int[] keptIndex = new int[MAX_KEPT], keptFaces = new int[MAX_KEPT];
    private final double[] keptNx = new double[MAX_KEPT], keptNy = new double[MAX_KEPT], keptNz = new double[MAX_KEPT];
    /** The last tick's leaders, on model {@code seedModel}, with this tick's order of each once measured. */
    private final OdeChunk[] seedChunk = new OdeChunk[MAX_SEEDS];
    private final int[] seedIndex = new int[MAX_SEEDS], seedFace = new int[MAX_SEEDS];
    private final double[] seedNx = new double[MAX_SEEDS], seedNy = new double[MAX_SEEDS], seedNz = new double[MAX_SEEDS];
    private final long[] seedOrder = new long[MAX_SEEDS];
    private int seedCount;
    private ChunkModel seedModel;
    /** For {@link #finishBySorting}: the candidates in order. */
    private long[] sorted = new long[1024];
    /** The leaders' trimeshes, and a leader's face as the one-entry face map of its trimesh. */
    private final LeaderTrimeshes trimeshes = new LeaderTrimeshes();
    /** The leaders collided in one call, in the order of their faces ({@link #byFace}). */
    private final OdeChunk[] togetherChunk = new OdeChunk[CollisionModel.CONTACTS_PER_COLLIDE];
    private final int[] togetherIndex = new int[CollisionModel.CONTACTS_PER_COLLIDE];
    private final int[] togetherFaces = new int[CollisionModel.CONTACTS_PER_COLLIDE];
    private final int[] oneFace = new int[1];
    private final double[] centre = new double[3];
    /** {@link GimpactDepth#depth}'s face normal and separating direction (only the depth is used). */
    private final double[] measured = new double[6];
    private int keptCount;
    private int candidates;
    private long alone;

    ForceShapingFaces(double parallelDegrees) {
        cosParallel = Math.cos(Math.toRadians(parallelDegrees));
        sinParallel = Math.sin(Math.toRadians(parallelDegrees));
    }

    /**
     * Collides the sphere of {@code radius} centred at mesh point (x, y, z) with the triangles that
     * can shape the thesis's force, writing their contacts into {@code out}; returns their number.
     * On a model it cannot select for (two-sided, or one trimesh) every contact is collided.
     */
    int collide(CollisionModel model, double x, double y, double z, double radius, Contacts out) {
        if (model.sidedness() != Sidedness.ONE_SIDED || !(model instanceof ChunkModel chunked)) {
            candidates = -1;
            return model.collide(x, y, z, radius, out);
        }
        int k = select(chunked, x, y, z, radius);
        out.clear();
        model.placeSphere(x, y, z, radius);
        if (k > 1 && k <= CollisionModel.CONTACTS_PER_COLLIDE) {
            // All the leaders in one call. GIMPACT computes each triangle's contact on its own and
            // then merges contacts whose points hash alike (two leaders' contacts at a shared
            // crease), each contact it reports a copy of one triangle's own; so the call's
            // contacts are the leaders' own, and a leader the merge took out (or one GIMPACT's
            // floats find just out of reach) is collided alone.
            // In the order of their faces, not the filter's: the leaders of one tick are often
            // those of the last ranked anew, and the same triangles in the same order are the
            // kept trimesh. Its contacts are the same in any order of its triangles (each
            // triangle's own), and the filter's sum does not hang on the order they come in.
            byFace(k);
            int n = model.odeCollideGeom(trimeshes.together(togetherChunk, togetherIndex, k));
            long reported = reported(model, n, k);
            if (reported != 0) {
                model.addContacts(n, togetherFaces, null, out);
                for (int j = 0; j < k; j++) {
                    if ((reported & (1L << j)) == 0) {
                        oneFace[0] = togetherFaces[j];
                        model.collideGeom(trimeshes.of(togetherChunk[j], togetherIndex[j]), oneFace, out);
                        alone++;
                    }
                }
                return out.count();
            }
        }
        for (int i = 0; i < k; i++) {
            oneFace[0] = keptFaces[i];
            model.collideGeom(trimeshes.of(keptChunk[i], keptIndex[i]), oneFace, out);
            alone++;
        }
        return out.count();
    }

    /**
     * The triangles of the leaders' trimesh that ode4j's first {@code n} contacts in the model's
     * buffer are of, one bit each (bit {@code j}: triangle {@code j}), or 0 when they are not
     * {@code n} different ones of the {@code k}, or none (then each leader is collided alone).
     */
    private static long reported(CollisionModel model, int n, int k) {
        long seen = 0;
        for (int i = 0; i < n; i++) {
            int t = model.buffer.get(i).side1;
            if (t < 0 || t >= k || (seen & (1L << t)) != 0) {
                return 0;
            }
            seen |= 1L << t;
        }
        return seen;
    }

    /** Copies the first {@code k} leaders into {@link #togetherChunk} and its peers, in the order of their faces. */
    private void byFace(int k) {
        for (int i = 0; i < k; i++) {
            int face = keptFaces[i], j = i;
            while (j > 0 && togetherFaces[j - 1] > face) {
                togetherFaces[j] = togetherFaces[j - 1];
                togetherChunk[j] = togetherChunk[j - 1];
                togetherIndex[j] = togetherIndex[j - 1];
                j--;
            }
            togetherFaces[j] = face;
            togetherChunk[j] = keptChunk[i];
            togetherIndex[j] = keptIndex[i];
        }
    }

    /** Leaders collided on a trimesh of their own so far: those of a call that merged, or of ticks not collided together. */
    long aloneCollides() {
        return alone;
    }

    /** Trimeshes built for the leaders so far ({@link LeaderTrimeshes#builds}). */
    long trimeshBuilds() {
        return trimeshes.builds();
    }

    /** Writes the faces of the leaders the last {@link #select} kept into {@code faces}; returns how many. */
    int leaderFaces(int[] faces) {
        System.arraycopy(keptFaces, 0, faces, 0, keptCount);
        return keptCount;
    }

    /** Triangles the sphere's bounds reached in the last {@link #collide} (-1: it collided every contact). */
    int lastCandidates() {
        return candidates;
    }

    /**
     * Keeps the triangles that lead the groups of parallel normals under the sphere; returns how
     * many.
     */
    int select(ChunkModel model, double x, double y, double z, double radius) {
        model.toOde(x, y, z, centre);
        double px = centre[0], py = centre[1], pz = centre[2], r = radius * model.odeScale;
        findChunks(model, model.chunksNear(x, y, z, radius), px, py, pz, r);
        count = 0;
        keptCount = 0;
        if (model != seedModel) {
            seedCount = 0; // the last tick's leaders are triangles of another model
        }
        for (int k = 0; k < seedCount; k++) {
            seedOrder[k] = UNMEASURED;
        }
        // The filter's greedy grouping without sorting the triangles: the first in its order
        // among those not yet grouped leads a new group, which takes every ungrouped triangle
        // within the parallel angle of it (none of them is within it of an earlier leader, or it
        // would be grouped). The runs are taken in the order of their bounds, and expanded and
        // measured only while they could beat the best so far; a run whose normals all lie
        // within the angle of a leader is grouped whole, expanded or not.
        while (keptCount < MAX_KEPT) {
            if (keptCount == PASSES_BEFORE_SORTING) {
                // A rough surface with many directions: each pass would cost as much as sorting.
                boundRunsUpTo(model, OUT, px, py, pz, r);
                finishBySorting(model, px, py, pz, r);
                break;
            }
            // The last tick's leaders still ungrouped, measured again, start the search: the
            // cursor has barely moved, so one of them is usually first or nearly, and few runs
            // can then beat it.
            long best = OUT;
            int bestFace = Integer.MAX_VALUE, lead = -1, seed = -1;
            for (int k = 0; k < seedCount; k++) {
                if (seedOrder[k] == OUT || groupedByLeaders(seedNx[k], seedNy[k], seedNz[k])) {
                    continue;
                }
                if (seedOrder[k] == UNMEASURED) {
                    seedOrder[k] = orderOf(seedChunk[k], seedIndex[k], px, py, pz, r);
                }
                if (seedOrder[k] < best || (seedOrder[k] == best && seedFace[k] < bestFace)) {
                    best = seedOrder[k];
                    bestFace = seedFace[k];
                    seed = k;
                }
            }
            if (pending > 0) {
                boundRunsUpTo(model, best, px, py, pz, r); // the chunks that could beat the best so far
            }
            if (!inBoundOrder) {
                sortRunsUpTo(best);
            }
            for (int q = 0; q < runs; q++) {
                int run = sortedRuns[q];
                if (runBound[run] > best) {
                    break; // in bound order: nothing from here on can come before the best
                }
                if (runState[run] == UNEXPANDED) {
                    expand(run, px, py, pz, r);
                }
                for (int m = runMask[run]; m != 0; m &= m - 1) {
                    int c = SLOTS * run + Integer.numberOfTrailingZeros(m);
                    if (order[c] == UNMEASURED && bound[c] <= best && measure(c, px, py, pz, r) == OUT) {
                        continue;
                    }
                    if (order[c] < best || (order[c] == best && best != OUT && face(model, c) < bestFace)) {
                        best = order[c];
                        bestFace = face(model, c);
                        lead = c;
                        seed = -1;
                    }
                }
            }
            if (lead >= 0) {
                keep(model, lead);
            } else if (seed >= 0) {
                keepSeed(seed);
            } else {
                break;
            }
            if (pending > 0) {
                // The chunks no pass has needed yet: those of the new leader's group whole are out.
                dropChunksWithin(model, keptNx[keptCount - 1], keptNy[keptCount - 1], keptNz[keptCount - 1]);
            }
            group(keptNx[keptCount - 1], keptNy[keptCount - 1], keptNz[keptCount - 1]);
            if (!inBoundOrder) {
                sortRunsUpTo(OUT); // the runs the first group left, now all of them
            }
        }
        // This tick's leaders seed the next one's search.
        seedModel = model;
        seedCount = Math.min(keptCount, MAX_SEEDS);
        for (int k = 0; k < seedCount; k++) {
            seedChunk[k] = keptChunk[k];
            seedIndex[k] = keptIndex[k];
            seedFace[k] = keptFaces[k];
            seedNx[k] = keptNx[k];
            seedNy[k] = keptNy[k];
            seedNz[k] = keptNz[k];
        }
        candidates = count;
        return keptCount;
    }

    /** Whether a triangle of normal (x, y, z) is within the parallel angle of a leader found so far. */
    private boolean groupedByLeaders(double x, double y, double z) {
        return groupedByLeaders(0, x, y, z);
    }

    /** Whether a triangle of normal (x, y, z) is within the parallel angle of a leader from the {@code from}th on. */
    private boolean groupedByLeaders(int from, double x, double y, double z) {
        for (int g = from; g < keptCount; g++) {
            if (keptNx[g] * x + keptNy[g] * y + keptNz[g] * z >= cosParallel) {
                return true;
            }
        }
        return false;
    }

    /** Makes the last tick's leader {@code k} the next leader. */
    private void keepSeed(int k) {
        keep(seedChunk[k], seedIndex[k], seedFace[k], seedNx[k], seedNy[k], seedNz[k]);
    }

    /** Makes candidate {@code c} the next leader. */
    private void keep(ChunkModel model, int c) {
        OdeChunk chunk = runChunk[c / SLOTS];
        int t = triangle(c);
        float[] pl = chunk.planes();
        keep(chunk, t, face(model, c), pl[12 * t], pl[12 * t + 1], pl[12 * t + 2]);
    }

    /** Candidate {@code c}'s triangle in its chunk. */
    private int triangle(int c) {
        int run = c / SLOTS;
        return runChunk[run].subStart()[runIndex[run]] + c % SLOTS;
    }

    /** Makes triangle {@code index} of {@code chunk}, mesh face {@code face} of normal (x, y, z), the next leader. */
    private void keep(OdeChunk chunk, int index, int face, double x, double y, double z) {
        keptNx[keptCount] = x;
        keptNy[keptCount] = y;
        keptNz[keptCount] = z;
        keptChunk[keptCount] = chunk;
        keptIndex[keptCount] = index;
        keptFaces[keptCount++] = face;
    }

    /**
     * Groups with the new leader of normal (lx, ly, lz) every candidate within the parallel angle
     * of it (the leader too): whole runs by their normal cones where they lie wholly within it,
     * candidate by candidate where the cone straddles it. Runs not yet expanded and straddling are
     * left so: {@link #expand} tests each triangle against every leader.
     */
    private void group(double lx, double ly, double lz) {
        int live = 0;
        for (int q = 0; q < runs; q++) {
            int run = sortedRuns[q];
            if (runState[run] == DEAD) {
                continue;
            }
            OdeChunk chunk = runChunk[run];
            double[] cones = runCone;
            int k = 5 * run;
            double cosAxis = Vec3.dot(lx, ly, lz, cones[k], cones[k + 1], cones[k + 2]);
            double cosHalf = cones[k + 3], sinHalf = cones[k + 4];
            // Wholly within: cos(axis angle) >= cos(angle - half); wholly beyond: cos(axis angle)
            // < cos(angle + half). Margins for rounding.
            if (ChunkBounds.coneWithin(cosAxis, cosHalf, sinHalf, cosParallel, sinParallel)) {
                runState[run] = DEAD;
                continue;
            }
            if (runState[run] == EXPANDED && !(cosHalf > 0 && cosAxis < cosParallel * cosHalf - sinParallel * sinHalf - 1e-9)) {
                // Straddling: the candidates within the angle go.
                float[] pl = chunk.planes();
                int start = chunk.subStart()[runIndex[run]], mask = runMask[run];
                for (int m = mask; m != 0; m &= m - 1) {
                    int i = Integer.numberOfTrailingZeros(m), t = 12 * (start + i);
                    if (lx * pl[t] + ly * pl[t + 1] + lz * pl[t + 2] >= cosParallel) {
                        mask &= ~(1 << i);
                    }
                }
                runMask[run] = mask;
                if (mask == 0) {
                    runState[run] = DEAD;
                    continue;
                }
            }
            sortedRuns[live++] = run; // the runs left, in the order they were in
        }
        runs = live;
    }

    /**
     * The rest of the greedy grouping in one pass: every run left expanded, every candidate left
     * measured, sorted in the filter's order (equal depths by face), each then leading a group
     * unless it is within the parallel angle of a leader found in this pass (none found before
     * is: those within their angle are out already).
     */
    private void finishBySorting(ChunkModel model, double px, double py, double pz, double r) {
        int n = 0;
        for (int q = 0; q < runs; q++) {
            int run = sortedRuns[q];
            if (runState[run] == UNEXPANDED) {
                expand(run, px, py, pz, r);
            }
            for (int m = runMask[run]; m != 0; m &= m - 1) {
                int c = SLOTS * run + Integer.numberOfTrailingZeros(m);
                if (measure(c, px, py, pz, r) != OUT) {
                    if (n == sorted.length) {
                        sorted = Arrays.copyOf(sorted, 2 * n);
                    }
                    sorted[n++] = order[c] | c;
                }
            }
        }
        Arrays.sort(sorted, 0, n);
        for (int k = 1; k < n; k++) {
            long key = sorted[k];
            int j = k;
            while (j > 0 && (sorted[j - 1] >>> 32) == (key >>> 32) && face(model, (int) sorted[j - 1]) > face(model, (int) key)) {
                sorted[j] = sorted[j - 1];
                j--;
            }
            sorted[j] = key;
        }
        int first = keptCount;
        for (int k = 0; k < n && keptCount < MAX_KEPT; k++) {
            int c = (int) sorted[k];
            float[] pl = runChunk[c / SLOTS].planes();
            int t = 12 * triangle(c);
            if (!groupedByLeaders(first, pl[t], pl[t + 1], pl[t + 2])) {
                keep(model, c);
            }
        }
    }

    /**
     * Finds the chunks the cursor can touch, with an upper bound of their triangles' depths from
     * their bounds in the model's one array ({@link ChunkBounds}). Their runs are bounded only
     * when a search needs them, as their bound beats the best so far ({@link #boundRunsUpTo});
     * a chunk whose normals all lie within a leader's angle is grouped whole before that
     * ({@link #dropChunksWithin}), its runs never bounded, its own arrays never read.
     */
    private void findChunks(ChunkModel model, int chunks, double px, double py, double pz, double r) {
        runs = 0;
        slots = 0;
        pending = 0;
        double[] b = model.chunkBounds();
        if (pendingChunk.length < chunks) {
            pendingChunk = new int[Math.max(chunks, 2 * pendingChunk.length)];
            pendingBound = new long[pendingChunk.length];
        }
        for (int h = 0; h < chunks; h++) {
            int at = ChunkBounds.STRIDE * model.hitIndex(h);
            double upper = ChunkBounds.depthAbove(b[at], b[at + 1], b[at + 2], b[at + ChunkBounds.RADIUS], b[at + ChunkBounds.AXIS],
                    b[at + ChunkBounds.AXIS + 1], b[at + ChunkBounds.AXIS + 2], b[at + ChunkBounds.COS], b[at + ChunkBounds.SIN],
                    b[at + ChunkBounds.SLAB], px, py, pz, r);
            if (!(upper > 0)) {
                continue; // nothing in it can touch
            }
            pendingChunk[pending] = h;
            pendingBound[pending++] = key(upper);
        }
        inBoundOrder = false;
    }

    /**
     * Bounds the runs of the chunks still pending whose bound is at most {@code limit} (so that
     * a triangle of theirs could come before or equal a candidate of order {@code limit}) and
     * leaves the others pending.
     */
    private void boundRunsUpTo(ChunkModel model, long limit, double px, double py, double pz, double r) {
        int left = 0;
        for (int j = 0; j < pending; j++) {
            if (pendingBound[j] <= limit) {
                addRuns(model.hitChunk(pendingChunk[j]), px, py, pz, r);
            } else {
                pendingChunk[left] = pendingChunk[j];
                pendingBound[left++] = pendingBound[j];
            }
        }
        pending = left;
    }

    /**
     * Drops the chunks still pending whose cone of normals lies wholly within the parallel angle
     * of the leader of normal (lx, ly, lz): its group takes every triangle of theirs.
     */
    private void dropChunksWithin(ChunkModel model, double lx, double ly, double lz) {
        double[] b = model.chunkBounds();
        int left = 0;
        for (int j = 0; j < pending; j++) {
            int at = ChunkBounds.STRIDE * model.hitIndex(pendingChunk[j]);
            double cosAxis = Vec3.dot(lx, ly, lz, b[at + ChunkBounds.AXIS], b[at + ChunkBounds.AXIS + 1], b[at + ChunkBounds.AXIS + 2]);
            if (!ChunkBounds.coneWithin(cosAxis, b[at + ChunkBounds.COS], b[at + ChunkBounds.SIN], cosParallel, sinParallel)) {
                pendingChunk[left] = pendingChunk[j];
                pendingBound[left++] = pendingBound[j];
            }
        }
        pending = left;
    }

    /**
     * Adds the runs of {@code chunk} whose bounding sphere the cursor reaches to the runs left,
     * with an upper bound of their triangles' depths ({@link ChunkBounds#depthAbove}, from the
     * run's sphere, cone and slab).
     */
    private void addRuns(OdeChunk chunk, double px, double py, double pz, double r) {
        float[] sp = chunk.subSpheres(), slabs = chunk.subSlabs();
        double[] cones = chunk.subCones();
        for (int k = 0; k < chunk.runs(); k++) {
            double upper = ChunkBounds.depthAbove(sp[4 * k], sp[4 * k + 1], sp[4 * k + 2], sp[4 * k + 3], cones[5 * k], cones[5 * k + 1],
                    cones[5 * k + 2], cones[5 * k + 3], cones[5 * k + 4], slabs[k], px, py, pz, r);
            if (!(upper > 0)) {
                continue; // nothing in it can touch (and a negative depth has no place in the order)
            }
            if (slots == runChunk.length) {
                int n = 2 * slots;
                runChunk = Arrays.copyOf(runChunk, n);
                runIndex = Arrays.copyOf(runIndex, n);
                runState = Arrays.copyOf(runState, n);
                runMask = Arrays.copyOf(runMask, n);
                runBound = Arrays.copyOf(runBound, n);
                runCone = Arrays.copyOf(runCone, 5 * n);
                sortedRuns = Arrays.copyOf(sortedRuns, n);
                byBound = Arrays.copyOf(byBound, n);
                bound = Arrays.copyOf(bound, SLOTS * n);
                order = Arrays.copyOf(order, SLOTS * n);
            }
            int run = slots++;
            runChunk[run] = chunk;
            runIndex[run] = k;
            System.arraycopy(cones, 5 * k, runCone, 5 * run, 5);
            runState[run] = UNEXPANDED;
            runMask[run] = 0;
            runBound[run] = key(upper);
            // Appended in the tree's order: the first pass, which starts from the last tick's
            // leaders, reads the few runs whose bound can beat them whatever the order, and its
            // group then takes out most of the rest before they are sorted (see select).
            sortedRuns[runs++] = run;
        }
        inBoundOrder = false;
    }

    /**
     * Puts the runs left whose bound is at most {@code limit} first, in the order of their bounds
     * (the smallest first, equal ones by index, as a sort of all of them would), and the others
     * after them in any order; once {@code limit} is {@link #OUT} all of them are in order.
     */
    private void sortRunsUpTo(long limit) {
        int hot = 0, cold = runs;
        for (int q = 0; q < runs; q++) {
            int run = sortedRuns[q];
            if (runBound[run] <= limit) {
                byBound[hot++] = runBound[run] | run;
            } else {
                byBound[--cold] = run;
            }
        }
        Arrays.sort(byBound, 0, hot);
        for (int q = 0; q < runs; q++) {
            sortedRuns[q] = (int) byBound[q];
        }
        inBoundOrder = hot == runs;
    }

    /**
     * Stores the triangles of run {@code run} that the cursor can touch and that no leader found
     * so far groups: bounding sphere against the cursor, then GIMPACT's first test (the face plane
     * within the radius), with an upper bound of the depth.
     */
    private void expand(int run, double px, double py, double pz, double r) {
        OdeChunk chunk = runChunk[run];
        float[] sp = chunk.spheres(), pl = chunk.planes(), v = chunk.vertices();
        int[] corners = chunk.corners(), subStart = chunk.subStart();
        // Rounding room for the bounds: they must not fall below the depth as measured.
        double slack = 1e-9 * r;
        int start = subStart[runIndex[run]], mask = 0;
        for (int i = start, end = subStart[runIndex[run] + 1]; i < end; i++) {
            // Grouped by a leader found so far, first: it needs the normal alone, and it takes
            // out about half of a run straddling a group's edge.
            int k = 12 * i;
            double fx = pl[k], fy = pl[k + 1], fz = pl[k + 2];
            if (groupedByLeaders(fx, fy, fz) || (fx == 0 && fy == 0 && fz == 0)) {
                continue;
            }
            double dx = sp[4 * i] - px, dy = sp[4 * i + 1] - py, dz = sp[4 * i + 2] - pz, reach = r + sp[4 * i + 3];
            double d2 = Vec3.lengthSquared(dx, dy, dz);
            if (d2 > reach * reach) {
                continue;
            }
            int a = 3 * corners[3 * i];
            double plane = fx * (px - v[a]) + fy * (py - v[a + 1]) + fz * (pz - v[a + 2]);
            if (plane > r || plane < -r) {
                continue; // GIMPACT's first test: the face plane out of reach
            }
            // No deeper than over the triangle (r - plane). In front of it, no nearer than the
            // plane's distance and the bounding circle in the plane allow: the centre projects
            // sqrt(d2 - plane^2) from the centroid, so at least that less the radius from the
            // triangle. (Behind it, GIMPACT reports r plus the distance behind.)
            double upper = r - plane;
            if (plane >= 0) {
                double across = Math.max(0, Math.sqrt(Math.max(0, d2 - plane * plane)) - sp[4 * i + 3]);
                upper = Math.min(upper, r - Math.sqrt(plane * plane + across * across));
            }
            upper += slack;
            if (!(upper > 0)) {
                continue;
            }
            int c = SLOTS * run + (i - start);
            bound[c] = key(upper);
            order[c] = UNMEASURED;
            mask |= 1 << (i - start);
            count++;
        }
        runMask[run] = mask;
        runState[run] = mask != 0 ? EXPANDED : DEAD;
    }

    /**
     * Measures candidate {@code c} if it is not yet; returns its order ({@link #OUT}: it does not
     * touch, and it leaves its run's candidates).
     */
    private long measure(int c, double px, double py, double pz, double r) {
        if (order[c] == UNMEASURED) {
            order[c] = orderOf(runChunk[c / SLOTS], triangle(c), px, py, pz, r);
            if (order[c] == OUT) {
                runMask[c / SLOTS] &= ~(1 << (c % SLOTS));
            }
        }
        return order[c];
    }

    /** Triangle {@code i} of {@code chunk} measured: its order, or {@link #OUT} when it does not touch. */
    private long orderOf(OdeChunk chunk, int i, double px, double py, double pz, double r) {
        double depth = GimpactDepth.depth(chunk, i, px, py, pz, r, measured);
        return depth > 0 ? key(depth) : OUT;
    }

    /** The filter's order as one number, smaller first: deeper first, as floats (GIMPACT's precision). */
    private static long key(double depth) {
        return (long) (Integer.MAX_VALUE - Float.floatToIntBits((float) depth)) << 32;
    }

    /** Candidate {@code c}'s face of the mesh. */
    private int face(ChunkModel model, int c) {
        int key = runChunk[c / SLOTS].triangles()[triangle(c)];
        int[] faceOfKey = model.faceOfKey();
        return faceOfKey == null ? key : faceOfKey[key];
    }
}
