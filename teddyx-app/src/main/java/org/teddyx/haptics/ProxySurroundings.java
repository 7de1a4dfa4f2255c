package org.teddyx.haptics;

import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.haptics.collision.GimpactDepth;
import org.teddyx.haptics.collision.OdeChunk;
import org.teddyx.haptics.collision.SphereSweep;

/**
 * What the {@link VirtualProxy} needs to know of the mesh around it, found by a bounded search of
 * our own over a {@link ChunkModel}'s floats: whether its sphere overlaps the mesh somewhere, and
 * the planes of the surfaces within its skin. Each triangle is measured as ode4j's GIMPACT would
 * measure it ({@link GimpactDepth}), so these are the planes the contacts of ode4j's
 * {@code collide} give; but ode4j computes the contact of every triangle the sphere reaches (some
 * 500 under a 5 mm cursor on a 100k-triangle figure, at about a microsecond and a kilobyte each)
 * and a proxy tick asks a few dozen such questions. Here the chunk tree finds the chunks, and lower
 * bounds of the distance to a run of 16 triangles (its sphere, its slab) and to a triangle (its
 * sphere) pass over every triangle that cannot answer: an overlap is sought only among triangles
 * that could be nearer than the radius, and stops at the first; the planes are the
 * {@link #MAX_PLANES} nearest, so once that many are found a run farther than the farthest kept is
 * not read. Servo thread only; allocates nothing.
 */
final class ProxySurroundings {
    /** Planes kept at most: the nearest ones. */
    static final int MAX_PLANES = 32;
    /** Two planes whose directions are this close (cosine) are one plane, at the nearer gap. */
    static final double SAME_DIRECTION = 1 - 1e-6;

    private final boolean bounded;
    private final double[] ux = new double[MAX_PLANES], uy = new double[MAX_PLANES], uz = new double[MAX_PLANES];
    private final double[] gap = new double[MAX_PLANES];
    private final double[] measure = new double[6];
    private final double[] ode = new double[3];
    private final double[] corners = new double[9];
    private int planes;
    /** The runs {@link #gatherAround} found: run {@code runIndex[j]} of chunk {@code near[runChunk[j]]}. */
    private OdeChunk[] near = new OdeChunk[0];
    private int[] runChunk = new int[0], runIndex = new int[0];
    private int nearRuns;
    /** The ball (mesh frame) those runs hold every triangle within, and the model they are of. */
    private ChunkModel aroundModel, sizedFor;
    private double ax, ay, az, aroundReach;

    /**
     * @param bounded true: the bounded search; false: every triangle of every chunk measured, the
     *     brute-force peer the search is checked against
     */
    ProxySurroundings(boolean bounded) {
        this.bounded = bounded;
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
        for (int h = 0; h < chunks; h++) {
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
     * (every run of the model for the brute-force peer): the one search of the chunk tree of a
     * proxy's tick, whose planes and sweeps then read only these runs. Allocates only when a model
     * has more runs than any before.
     */
    void gatherAround(ChunkModel model, double x, double y, double z, double reach) {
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
        for (int h = 0; h < chunks; h++) {
            OdeChunk chunk = bounded ? model.hitChunk(h) : model.chunk(h);
            near[h] = chunk;
            float[] runSpheres = chunk.subSpheres(), slabs = chunk.subSlabs();
            double[] cones = chunk.subCones();
            for (int k = 0, runs = chunk.runs(); k < runs; k++) {
                if (!bounded || lowerBound(runSpheres, cones, slabs, k, px, py, pz) <= r) {
                    runChunk[nearRuns] = h;
                    runIndex[nearRuns++] = k;
                }
            }
        }
    }

    /**
     * Whether the runs gathered last hold every triangle within {@code reach} of mesh point
     * (x, y, z) of {@code model}: the point's ball lies inside the one they were gathered for.
     */
    boolean covers(ChunkModel model, double x, double y, double z, double reach) {
        double dx = x - ax, dy = y - ay, dz = z - az;
        return model == aroundModel && Math.sqrt(dx * dx + dy * dy + dz * dz) + reach <= aroundReach;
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
        }
        sizedFor = model;
    }

    /**
     * {@link #gather}'s planes, from the runs gathered last, which must {@link #covers cover} the
     * point's reach.
     */
    int planesNear(double x, double y, double z, double reach, double radius) {
        planes = 0;
        ChunkModel model = aroundModel;
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], r = reach * s;
        for (int j = 0; j < nearRuns; j++) {
            OdeChunk chunk = near[runChunk[j]];
            int k = runIndex[j];
            if (bounded && lowerBound(chunk.subSpheres(), chunk.subCones(), chunk.subSlabs(), k, px, py, pz) > farthest(r, s, radius)) {
                continue;
            }
            float[] spheres = chunk.spheres();
            for (int i = chunk.subStart()[k], end = chunk.subStart()[k + 1]; i < end; i++) {
                if (bounded && sphereBound(spheres, i, px, py, pz) > farthest(r, s, radius)) {
                    continue;
                }
                double depth = GimpactDepth.depth(chunk, i, px, py, pz, r, measure);
                if (depth == depth) {
                    offer(measure[GimpactDepth.SEPARATION], measure[GimpactDepth.SEPARATION + 1],
                            measure[GimpactDepth.SEPARATION + 2], Math.abs(r - depth) / s - radius);
                }
            }
        }
        return planes;
    }

    /**
     * The first fraction of the move (mx, my, mz) from mesh point (x, y, z) at which the sphere of
     * {@code radius} overlaps a triangle of the runs gathered last by {@code touch} (mesh units),
     * 1 when it does not within the move ({@link SphereSweep}, in closed form on the chunks'
     * floats). The runs must {@link #covers cover} the move's start and end at {@code radius}.
     * A run and then a triangle is passed over when its bounding sphere or slab lies farther than
     * that from the part of the move before the first impact found so far. Degenerate triangles
     * are passed over, as GIMPACT passes over them.
     */
    double sweep(double x, double y, double z, double mx, double my, double mz, double radius, double touch) {
        ChunkModel model = aroundModel;
        double s = model.odeScale;
        model.toOde(x, y, z, ode);
        double px = ode[0], py = ode[1], pz = ode[2], dx = mx * s, dy = my * s, dz = mz * s, rho = (radius - touch) * s;
        double first = SphereSweep.NONE;
        for (int j = 0; j < nearRuns; j++) {
            OdeChunk chunk = near[runChunk[j]];
            int k = runIndex[j];
            double until = Math.min(first, 1);
            if (bounded && segmentBound(chunk.subSpheres(), chunk.subCones(), chunk.subSlabs(), k, px, py, pz, dx, dy, dz, until) > rho) {
                continue;
            }
            float[] spheres = chunk.spheres(), pl = chunk.planes();
            for (int i = chunk.subStart()[k], end = chunk.subStart()[k + 1]; i < end; i++) {
                if (pl[12 * i] == 0 && pl[12 * i + 1] == 0 && pl[12 * i + 2] == 0) {
                    continue;
                }
                if (bounded && segmentSphereBound(spheres, i, px, py, pz, dx, dy, dz, Math.min(first, 1)) > rho) {
                    continue;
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

    /** A lower bound of the distance from (px, py, pz) to run {@code k}: beyond its sphere, and beyond its slab. */
    private static double lowerBound(float[] runSpheres, double[] cones, float[] slabs, int k, double px, double py, double pz) {
        double dx = px - runSpheres[4 * k], dy = py - runSpheres[4 * k + 1], dz = pz - runSpheres[4 * k + 2];
        double sphere = Math.sqrt(dx * dx + dy * dy + dz * dz) - runSpheres[4 * k + 3];
        double slab = Math.abs(cones[5 * k] * dx + cones[5 * k + 1] * dy + cones[5 * k + 2] * dz) - slabs[k];
        return Math.max(sphere, slab);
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
        double h1 = h0 + until * (nx * dx + ny * dy + nz * dz);
        double across = (h0 > 0) == (h1 > 0) ? Math.min(Math.abs(h0), Math.abs(h1)) : 0; // 0: the segment crosses the mid-plane
        return Math.max(sphere, across - slabs[k]);
    }

    private static double segmentSphereBound(float[] spheres, int i, double px, double py, double pz, double dx, double dy, double dz,
            double until) {
        return segmentDistance(spheres[4 * i], spheres[4 * i + 1], spheres[4 * i + 2], px, py, pz, dx, dy, dz, until) - spheres[4 * i + 3];
    }

    /** The distance from (cx, cy, cz) to the segment from (px, py, pz) to (px, py, pz) + until (dx, dy, dz). */
    private static double segmentDistance(double cx, double cy, double cz, double px, double py, double pz, double dx, double dy,
            double dz, double until) {
        double dd = dx * dx + dy * dy + dz * dz;
        double u = dd > 0 ? ((cx - px) * dx + (cy - py) * dy + (cz - pz) * dz) / dd : 0;
        u = Math.max(0, Math.min(until, u));
        double qx = px + u * dx - cx, qy = py + u * dy - cy, qz = pz + u * dz - cz;
        return Math.sqrt(qx * qx + qy * qy + qz * qz);
    }

    private static double sphereBound(float[] spheres, int i, double px, double py, double pz) {
        double dx = px - spheres[4 * i], dy = py - spheres[4 * i + 1], dz = pz - spheres[4 * i + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz) - spheres[4 * i + 3];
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
