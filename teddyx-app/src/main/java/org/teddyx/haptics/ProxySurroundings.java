package org.teddyx.haptics;

import org.teddyx.haptics.collision.ChunkBounds;
import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.haptics.collision.GimpactDepth;
import org.teddyx.haptics.collision.OdeChunk;
import org.teddyx.haptics.collision.SphereSweep;
import org.teddyx.mesh.Vec3;

/**
 * What the {@link VirtualProxy} needs to know of the mesh around it, found by a bounded search of
 * our own over a {@link ChunkModel}'s floats: the planes of the surfaces within its skin, how far
 * a move can go before the sphere overlaps the mesh, and whether it overlaps it somewhere. Each
 * triangle's plane is measured as ode4j's GIMPACT would measure it ({@link GimpactDepth}), so
 * these are the planes the contacts of ode4j's {@code collide} give, without ode4j's cost of a
 * contact for every triangle the sphere reaches; a move is swept in closed form
 * ({@link SphereSweep}). The chunk tree finds the chunks, and lower bounds of the distance to a
 * run of 16 triangles (the cylinder its sphere and slab bound) and to a triangle (the disk of its
 * sphere in its plane) pass over every triangle that cannot answer; the planes are the
 * {@link #MAX_PLANES} nearest, the nearest runs read first, so that a run farther than the
 * farthest kept is soon not read. docs/haptics.md has the counts. Servo thread only; allocates
 * nothing once sized for a model.
 */
final class ProxySurroundings {
    /** Planes kept at most: the nearest ones. */
    static final int MAX_PLANES = 32;
    /** Two planes whose directions are this close (cosine) are one plane, at the nearer gap. */
    static final double SAME_DIRECTION = 1 - 1e-6;
    /**
     * Runs measured first, the nearest by their bounds: some 128 triangles, so that the planes
     * kept fill with the nearest ones and the farthest of them is about the cursor's contact
     * before any other run is read. With the nearest four first (some 64 triangles), the planes
     * filled with triangles off to the side, and 254 triangles a move were measured at 1.3M
     * triangles, 101 at 82k (now 78 and 74; docs/haptics.md).
     */
    static final int FIRST_RUNS = 8;

    private final boolean bounded;
    private final boolean tight;
    private final double[] ux = new double[MAX_PLANES], uy = new double[MAX_PLANES], uz = new double[MAX_PLANES];
    private final double[] gap = new double[MAX_PLANES];
    private final double[] measure = new double[6];
    private final double[] ode = new double[3];
    private final double[] corners = new double[9];
    private int planes;
    /**
     * The runs {@link #gatherAround} found: run {@code runIndex[j]} of chunk {@code near[runChunk[j]]},
     * a lower bound of its distance from the point they were gathered around in {@code runBound[j]}.
     */
    private OdeChunk[] near = new OdeChunk[0];
    private int[] runChunk = new int[0], runIndex = new int[0];
    private double[] runBound = new double[0];
    /** The gathered runs nearest the point, nearest first: measured before the others. */
    private final int[] nearest;
    private final int firstRuns;
    private int nearRuns;
    /** The ball (mesh frame) those runs hold every triangle within, and the model they are of. */
    private ChunkModel aroundModel, sizedFor;
    private double ax, ay, az, aroundReach;

    /**
     * @param bounded true: the bounded search; false: every triangle of every chunk measured, the
     *     brute-force peer the search is checked against
     */
    ProxySurroundings(boolean bounded) {
        this(bounded, true);
    }

    /**
     * @param tight false: the bounds as they were before the cylinder and the disk (a run's
     *     sphere and slab apart, a triangle's sphere) and the runs read in the tree's order, for the
     *     peer the proxy is measured against; the same planes either way
     */
    ProxySurroundings(boolean bounded, boolean tight) {
        this(bounded, tight, FIRST_RUNS);
    }

    /**
     * As {@link #ProxySurroundings(boolean, boolean)}, the nearest {@code firstRuns} runs measured
     * first (the peer that reads four first, as before, finds the same planes, but for the order
     * of ones equally near).
     */
    ProxySurroundings(boolean bounded, boolean tight, int firstRuns) {
        this.bounded = bounded;
        this.tight = tight;
        this.firstRuns = firstRuns;
        this.nearest = new int[firstRuns];
    }

    /**
     * Whether the sphere of {@code radius} at mesh point (x, y, z) overlaps some triangle of the
     * model by more than {@code touch} (mesh units): GIMPACT's contact with it lies nearer the
     * centre than {@code radius - touch}.
     */
    boolean penetrates(ChunkModel model, double x, double y, double z, double radius, double touch) {
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], r = radius * s, limit = (radius - touch) * s;
        int chunks = bounded ? model.chunksNear(x, y, z, radius) : model.geomCount();
        double[] chunkBounds = model.chunkBounds();
        for (int h = 0; h < chunks; h++) {
            if (bounded && chunkFarther(chunkBounds, model.hitIndex(h), px, py, pz, limit)) {
                continue;
            }
            OdeChunk chunk = bounded ? model.hitChunk(h) : model.chunk(h);
            float[] spheres = chunk.spheres(), runSpheres = chunk.subSpheres(), slabs = chunk.subSlabs();
            double[] cones = chunk.subCones();
            int[] start = chunk.subStart();
            for (int k = 0, runs = chunk.runs(); k < runs; k++) {
                if (bounded && lowerBound(runSpheres, cones, slabs, k, px, py, pz) >= limit) {
                    continue;
                }
                for (int i = start[k], end = start[k + 1]; i < end; i++) {
                    if (bounded && sphereBound(spheres, i, px, py, pz) >= limit) {
                        continue;
                    }
                    double depth = GimpactDepth.depth(chunk, i, px, py, pz, r, measure);
                    if (Math.abs(r - depth) < limit) { // false for NaN: no contact
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /**
     * Finds the planes of the surfaces within {@code reach} of mesh point (x, y, z), the nearest
     * {@link #MAX_PLANES} of them: each through GIMPACT's closest point of a triangle, facing the
     * point, its gap the distance minus {@code radius} (mesh units); returns their number, nearest
     * first ({@link #ux} and so on give them). Gathers the runs around the point first, as
     * {@link #gatherAround} does.
     */
    int gather(ChunkModel model, double x, double y, double z, double reach, double radius) {
        gatherAround(model, x, y, z, reach);
        return planesNear(x, y, z, reach, radius);
    }

    /**
     * Gathers the runs of triangles that can lie within {@code reach} of mesh point (x, y, z)
     * (every run of the model for the brute-force peer): the search of the chunk tree of a move,
     * whose planes and, when the move stays within the skin, sweep read only these runs.
     * Allocates only when a model has more runs than any before.
     */
    private void gatherAround(ChunkModel model, double x, double y, double z, double reach) {
        if (model != sizedFor) {
            size(model);
        }
        aroundModel = model;
        ax = x;
        ay = y;
        az = z;
        aroundReach = reach;
        nearRuns = 0;
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], r = reach * s;
        int chunks = bounded ? model.chunksNear(x, y, z, reach) : model.geomCount();
        double[] chunkBounds = model.chunkBounds();
        for (int h = 0; h < chunks; h++) {
            if (bounded && chunkFarther(chunkBounds, model.hitIndex(h), px, py, pz, r)) {
                continue; // none of its runs is read: its triangles all lie beyond the reach
            }
            OdeChunk chunk = bounded ? model.hitChunk(h) : model.chunk(h);
            near[h] = chunk;
            float[] runSpheres = chunk.subSpheres(), slabs = chunk.subSlabs();
            double[] cones = chunk.subCones();
            for (int k = 0, runs = chunk.runs(); k < runs; k++) {
                double b = bounded ? lowerBound(runSpheres, cones, slabs, k, px, py, pz) : 0;
                if (b <= r) {
                    runBound[nearRuns] = b;
                    runChunk[nearRuns] = h;
                    runIndex[nearRuns++] = k;
                }
            }
        }
    }

    /**
     * Whether every triangle of chunk {@code k} lies farther than {@code reach} (ode4j's units)
     * from (px, py, pz), by a margin for rounding: the chunk's cylinder ({@link ChunkBounds}) lies
     * that far, read from the model's one array of chunk bounds. The box tree's test of the
     * chunk's box is looser by about the chunk's size on a curved surface; the cylinder passes
     * over a chunk before any of its runs is bounded from the chunk's own arrays.
     */
    private static boolean chunkFarther(double[] chunkBounds, int k, double px, double py, double pz, double reach) {
        return ChunkBounds.distanceBelow(chunkBounds, ChunkBounds.STRIDE * k, px, py, pz) > reach * (1 + 1e-9);
    }

    /**
     * Whether the runs gathered last hold every triangle within {@code reach} of mesh point
     * (x, y, z) of {@code model}: the point's ball lies inside the one they were gathered for.
     */
    private boolean covers(ChunkModel model, double x, double y, double z, double reach) {
        double dx = x - ax, dy = y - ay, dz = z - az;
        return model == aroundModel && Vec3.length(dx, dy, dz) + reach <= aroundReach;
    }

    /** The model the runs were last gathered from, so that a tick sized for another sizes afresh. */
    private void size(ChunkModel model) {
        int runs = 0;
        for (int h = 0, n = model.geomCount(); h < n; h++) {
            runs += model.chunk(h).runs();
        }
        if (near.length < model.geomCount()) {
            near = new OdeChunk[model.geomCount()];
        }
        if (runChunk.length < runs) {
            runChunk = new int[runs];
            runIndex = new int[runs];
            runBound = new double[runs];
        }
        sizedFor = model;
    }

    /** {@link #gather}'s planes, from the runs just gathered around the same point, with their bounds. */
    private int planesNear(double x, double y, double z, double reach, double radius) {
        planes = 0;
        ChunkModel model = aroundModel;
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], r = reach * s;
        if (!bounded || !tight) {
            for (int j = 0; j < nearRuns; j++) {
                if (!bounded || runBound[j] <= farthest(r, s, radius)) {
                    offerRun(j, px, py, pz, r, s, radius);
                }
            }
            return planes;
        }
        // The nearest runs first, by their bounds, so that the farthest plane kept soon shrinks to
        // about the cursor's contact and most other runs are passed over on their bound alone.
        int firsts = 0;
        for (int j = 0; j < nearRuns; j++) {
            double b = runBound[j];
            if (firsts < firstRuns || b < runBound[nearest[firsts - 1]]) {
                int at = firsts < firstRuns ? firsts++ : firsts - 1;
                while (at > 0 && runBound[nearest[at - 1]] > b) {
                    nearest[at] = nearest[at - 1];
                    at--;
                }
                nearest[at] = j;
            }
        }
        for (int f = 0; f < firsts; f++) {
            int j = nearest[f];
            if (runBound[j] <= farthest(r, s, radius)) {
                offerRun(j, px, py, pz, r, s, radius);
            }
            runBound[j] = Double.NaN; // measured
        }
        for (int j = 0; j < nearRuns; j++) {
            if (runBound[j] <= farthest(r, s, radius)) { // false for NaN
                offerRun(j, px, py, pz, r, s, radius);
            }
        }
        return planes;
    }

    /** Offers the planes of the triangles of gathered run {@code j} that can be among the nearest. */
    private void offerRun(int j, double px, double py, double pz, double r, double s, double radius) {
        OdeChunk chunk = near[runChunk[j]];
        int k = runIndex[j];
        float[] spheres = chunk.spheres(), pl = chunk.planes();
        for (int i = chunk.subStart()[k], end = chunk.subStart()[k + 1]; i < end; i++) {
            if (bounded && diskBound(spheres, pl, i, px, py, pz) > farthest(r, s, radius)) {
                continue;
            }
            double depth = GimpactDepth.depth(chunk, i, px, py, pz, r, measure);
            if (depth == depth) {
                offer(measure[GimpactDepth.SEPARATION], measure[GimpactDepth.SEPARATION + 1],
                        measure[GimpactDepth.SEPARATION + 2], Math.abs(r - depth) / s - radius);
            }
        }
    }

    /**
     * The first fraction of the move (mx, my, mz) from mesh point (x, y, z) at which the sphere of
     * {@code radius} overlaps a triangle of the runs gathered last by {@code touch} (mesh units),
     * 1 when it does not within the move ({@link SphereSweep}, in closed form on the chunks'
     * floats): among the runs gathered last when they {@link #covers cover} the move (as those of
     * the planes at its start do, for a move within the skin), else among the runs of a search of its own.
     * A run and then a triangle is passed over when its bounding sphere or slab lies farther than
     * that from the part of the move before the first impact found so far. Degenerate triangles
     * are passed over, as GIMPACT passes over them.
     */
    double sweep(ChunkModel model, double x, double y, double z, double mx, double my, double mz, double radius, double touch) {
        if (!covers(model, x, y, z, radius) || !covers(model, x + mx, y + my, z + mz, radius)) {
            // Not within the runs of the planes' search (a move longer than the skin): the move's own ball.
            double half = Vec3.length(mx, my, mz) / 2;
            gatherAround(model, x + mx / 2, y + my / 2, z + mz / 2, half * (1 + 1e-6) + radius * (1 + 1e-6));
        }
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], dx = mx * s, dy = my * s, dz = mz * s, rho = (radius - touch) * s;
        double first = SphereSweep.NONE;
        double length = Vec3.length(dx, dy, dz);
        for (int j = 0; j < nearRuns; j++) {
            OdeChunk chunk = near[runChunk[j]];
            int k = runIndex[j];
            float[] runSpheres = chunk.subSpheres(), slabs = chunk.subSlabs();
            double[] cones = chunk.subCones();
            double until = Math.min(first, 1);
            // The start's bound less the way to go, or the mean of the start's and the end's less
            // half the way (as for a triangle below), tight for a short move; the segment's own for a long one.
            if (bounded) {
                double start = lowerBound(runSpheres, cones, slabs, k, px, py, pz);
                double end = lowerBound(runSpheres, cones, slabs, k, px + dx, py + dy, pz + dz);
                if (start - until * length > rho || (start + end - length) / 2 > rho
                        || segmentBound(runSpheres, cones, slabs, k, px, py, pz, dx, dy, dz, until) > rho) {
                    continue;
                }
            }
            float[] spheres = chunk.spheres(), pl = chunk.planes();
            for (int i = chunk.subStart()[k], end = chunk.subStart()[k + 1]; i < end; i++) {
                if (pl[12 * i] == 0 && pl[12 * i + 1] == 0 && pl[12 * i + 2] == 0) {
                    continue;
                }
                if (bounded) {
                    // The distance to the disk changes no faster than the centre moves, so along the
                    // move it stays above the start's less the way gone, and above the mean of the
                    // start's and the end's less half the move (a slide along the surface).
                    double start = diskBound(spheres, pl, i, px, py, pz);
                    if (start - Math.min(first, 1) * length > rho
                            || (start + diskBound(spheres, pl, i, px + dx, py + dy, pz + dz) - length) / 2 > rho) {
                        continue;
                    }
                }
                first = Math.min(first, SphereSweep.timeOfImpact(chunk, i, px, py, pz, dx, dy, dz, rho, corners));
            }
        }
        return Math.min(first, 1);
    }

    /**
     * The same planes from the first {@code n} of ode4j's contacts of a sphere of {@code reach}
     * (for a model that is not chunked): a contact's closest point is the centre moved
     * {@code reach - depth} along the reported normal, its plane faces the centre.
     */
    int gather(Contacts contacts, int n, double reach, double radius) {
        planes = 0;
        for (int i = 0; i < n; i++) {
            double sign = -contacts.towardSurface(i, reach);
            offer(sign * contacts.nx(i), sign * contacts.ny(i), sign * contacts.nz(i), Math.abs(reach - contacts.depth(i)) - radius);
        }
        return planes;
    }

    /** How far (ode4j's units) a triangle may lie and still be kept: the reach, or the farthest kept plane once they are full. */
    private double farthest(double r, double s, double radius) {
        return planes < MAX_PLANES ? r : Math.min(r, (gap[planes - 1] + radius) * s);
    }

    /** Keeps the plane of direction (x, y, z) and gap {@code g} if it is among the nearest, one per direction. */
    private void offer(double x, double y, double z, double g) {
        if (planes == MAX_PLANES && g >= gap[planes - 1]) {
            return; // no nearer than the farthest kept, so no nearer than one of its direction either
        }
        for (int k = 0; k < planes; k++) {
            if (ux[k] * x + uy[k] * y + uz[k] * z >= SAME_DIRECTION) {
                if (g >= gap[k]) {
                    return;
                }
                remove(k); // the nearer of the two stands for both
                break;
            }
        }
        if (planes == MAX_PLANES) {
            if (g >= gap[planes - 1]) {
                return;
            }
            planes--;
        }
        int k = planes++;
        while (k > 0 && gap[k - 1] > g) {
            ux[k] = ux[k - 1];
            uy[k] = uy[k - 1];
            uz[k] = uz[k - 1];
            gap[k] = gap[k - 1];
            k--;
        }
        ux[k] = x;
        uy[k] = y;
        uz[k] = z;
        gap[k] = g;
    }

    private void remove(int k) {
        int tail = planes - k - 1;
        System.arraycopy(ux, k + 1, ux, k, tail);
        System.arraycopy(uy, k + 1, uy, k, tail);
        System.arraycopy(uz, k + 1, uz, k, tail);
        System.arraycopy(gap, k + 1, gap, k, tail);
        planes--;
    }

    /**
     * A lower bound of the distance from (px, py, pz) to run {@code k}: its triangles lie within
     * its sphere and within its slab, so within the cylinder of the sphere's radius around the
     * slab's axis, as thick as the slab; the distance to that cylinder. Near a smooth patch the
     * sphere alone is short by the run's radius, the slab alone by the patch's curvature (the
     * plane of a run off to the side passes close to the cursor), the cylinder by neither.
     */
    private double lowerBound(float[] runSpheres, double[] cones, float[] slabs, int k, double px, double py, double pz) {
        double dx = px - runSpheres[4 * k], dy = py - runSpheres[4 * k + 1], dz = pz - runSpheres[4 * k + 2];
        double h = Vec3.dot(cones[5 * k], cones[5 * k + 1], cones[5 * k + 2], dx, dy, dz);
        if (!tight) {
            return Math.max(Vec3.length(dx, dy, dz) - runSpheres[4 * k + 3], Math.abs(h) - slabs[k]);
        }
        double lateral = Math.sqrt(Math.max(0, dx * dx + dy * dy + dz * dz - h * h)) - runSpheres[4 * k + 3];
        double across = Math.abs(h) - slabs[k];
        return lateral > 0 ? across > 0 ? Math.sqrt(lateral * lateral + across * across) : lateral : Math.max(across, 0);
    }

    /**
     * A lower bound of the distance from run {@code k} to the segment from (px, py, pz) to
     * (px, py, pz) + until (dx, dy, dz): beyond its sphere, and beyond its slab.
     */
    private static double segmentBound(float[] runSpheres, double[] cones, float[] slabs, int k, double px, double py, double pz,
            double dx, double dy, double dz, double until) {
        double sphere = segmentDistance(runSpheres[4 * k], runSpheres[4 * k + 1], runSpheres[4 * k + 2], px, py, pz, dx, dy, dz, until)
                - runSpheres[4 * k + 3];
        double nx = cones[5 * k], ny = cones[5 * k + 1], nz = cones[5 * k + 2];
        double h0 = nx * (px - runSpheres[4 * k]) + ny * (py - runSpheres[4 * k + 1]) + nz * (pz - runSpheres[4 * k + 2]);
        double h1 = h0 + until * Vec3.dot(nx, ny, nz, dx, dy, dz);
        double across = (h0 > 0) == (h1 > 0) ? Math.min(Math.abs(h0), Math.abs(h1)) : 0; // 0: the segment crosses the mid-plane
        return Math.max(sphere, across - slabs[k]);
    }

    /** The distance from (cx, cy, cz) to the segment from (px, py, pz) to (px, py, pz) + until (dx, dy, dz). */
    private static double segmentDistance(double cx, double cy, double cz, double px, double py, double pz, double dx, double dy,
            double dz, double until) {
        double dd = Vec3.lengthSquared(dx, dy, dz);
        double u = dd > 0 ? ((cx - px) * dx + (cy - py) * dy + (cz - pz) * dz) / dd : 0;
        u = Math.max(0, Math.min(until, u));
        double qx = px + u * dx - cx, qy = py + u * dy - cy, qz = pz + u * dz - cz;
        return Vec3.length(qx, qy, qz);
    }

    /**
     * A lower bound of the distance from (px, py, pz) to triangle {@code i}: it lies in its plane
     * within its sphere, so within that disk (the plane's offset widened for the normal's float
     * rounding).
     */
    private double diskBound(float[] spheres, float[] planes, int i, double px, double py, double pz) {
        if (!tight) {
            return sphereBound(spheres, i, px, py, pz);
        }
        double dx = px - spheres[4 * i], dy = py - spheres[4 * i + 1], dz = pz - spheres[4 * i + 2];
        double h = Vec3.dot(planes[12 * i], planes[12 * i + 1], planes[12 * i + 2], dx, dy, dz), dd = Vec3.lengthSquared(dx, dy, dz);
        double lateral = Math.sqrt(Math.max(0, dd - h * h)) - spheres[4 * i + 3];
        double across = Math.abs(h) - 1e-6 * Math.sqrt(dd);
        return lateral > 0 ? across > 0 ? Math.sqrt(lateral * lateral + across * across) : lateral : Math.max(across, 0);
    }

    private static double sphereBound(float[] spheres, int i, double px, double py, double pz) {
        double dx = px - spheres[4 * i], dy = py - spheres[4 * i + 1], dz = pz - spheres[4 * i + 2];
        return Vec3.length(dx, dy, dz) - spheres[4 * i + 3];
    }

    double ux(int k) {
        return ux[k];
    }

    double uy(int k) {
        return uy[k];
    }

    double uz(int k) {
        return uz[k];
    }

    double gap(int k) {
        return gap[k];
    }
}
