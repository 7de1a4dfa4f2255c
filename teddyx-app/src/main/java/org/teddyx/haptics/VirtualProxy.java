package org.teddyx.haptics;

import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.mesh.Vec3;

/**
 * A god-object (Zilles and Salisbury 1995) with a sphere for a proxy (Ruspini, Kolarov and
 * Khatib 1997; CHAI3D's finger proxy). The proxy follows the device but never enters the mesh:
 * each tick it moves toward the device's position as far as it can, sliding along the surfaces it
 * touches, and a spring pulls the device to it. Because every step of the way is checked, a fast
 * push or a part thinner than the cursor cannot carry it through to the far side, as it carries a
 * penalty force.
 *
 * <p>Everything here is in the mesh's frame and units. The surfaces it touches are taken where
 * ode4j's GIMPACT puts them: a contact's closest point is the sphere centre moved {@code r - depth}
 * along the reported normal, and the constraint is the plane through it facing the centre. On a
 * chunked model ({@link ChunkModel}) {@link ProxySurroundings} measures the few triangles that
 * matter by GIMPACT's own steps, with no ode4j call; on another, ode4j's contacts are read.
 * Either way at most {@link ProxySurroundings#MAX_PLANES} planes are kept, the nearest. How far a
 * move can go is found in closed form on a chunked model ({@code collision.SphereSweep}, against
 * the triangles the planes' search found when the move stays within the skin); elsewhere, and in
 * the peer it is measured against, by samples along the move and a bisection at the first overlap.
 */
final class VirtualProxy {
    /** Constraints are gathered within this fraction of the radius beyond touching. */
    static final double SKIN = 0.05;
    /** Overlaps below this fraction of the radius count as touching: GIMPACT computes in floats. */
    static final double TOUCH = 1e-3;
    /** Sampled moves: steps along a path are at most this fraction of the radius, so no surface slips between two. */
    static final double STEP = 0.5;
    private static final int MAX_PLANES = ProxySurroundings.MAX_PLANES;
    /**
     * At most this many moves per tick, each to the projection for the planes around the proxy where it stands: on a
     * curved surface the proxy walks on across faces after a move the planes allowed whole, until
     * settled or out of moves (each costs collision searches the tick has to afford).
     */
    private static final int MAX_MOVES = 4;
    /** The proxy has settled once a move is below this fraction of the radius. */
    private static final double SETTLED = 1e-6;
    /** Sampled moves: bisections from the first overlapping sample toward the last free one. */
    private static final int BISECTIONS = 12;

    private final Contacts contacts;
    private final ProxySurroundings surroundings;
    /** Whether a move on a chunked model is swept in closed form (false: sampled and bisected, the peer it is measured against). */
    private final boolean swept;
    /** Keeps the nearest planes of ode4j's contacts. */
    private final ProxySurroundings fromContacts = new ProxySurroundings(true);
    private final double[] ux = new double[MAX_PLANES], uy = new double[MAX_PLANES], uz = new double[MAX_PLANES];
    private final double[] gap = new double[MAX_PLANES];
    private final double[] move = new double[3];
    private final int[] active = new int[3];
    private final double[] gram = new double[9], rhs = new double[3];
    private int planes;
    /** How far a gap may be missed by rounding, mesh units. */
    private double slack;
    private boolean placed;
    private double px, py, pz;

    VirtualProxy(Contacts scratch) {
        this(scratch, new ProxySurroundings(true));
    }

    /**
     * A proxy whose chunked-model queries go to {@code surroundings} (a brute-force one to check
     * the bounded search against), or, when it is null, to ode4j's contacts as on any other model
     * (the peer the search is measured against).
     */
    VirtualProxy(Contacts scratch, ProxySurroundings surroundings) {
        this(scratch, surroundings, true);
    }

    /**
     * As {@link #VirtualProxy(Contacts, ProxySurroundings)}; {@code swept} false: each move is
     * sampled every {@link #STEP} radii and bisected at a hit, each sample a search of the chunk
     * tree of its own, as before the closed-form sweep (the peer it is compared with).
     */
    VirtualProxy(Contacts scratch, ProxySurroundings surroundings, boolean swept) {
        this.contacts = scratch;
        this.surroundings = surroundings;
        this.swept = swept;
    }

    /** Forgets the proxy: it is placed again at the device once the device is clear of the mesh. */
    void reset() {
        placed = false;
    }

    boolean placed() {
        return placed;
    }

    /**
     * The mesh was replaced: the proxy stays where it is if it is clear of the new mesh, and is
     * placed again otherwise (it would be inside, held there by the faces around it).
     */
    void modelChanged(CollisionModel model, double radius) {
        if (placed && penetrates(model, px, py, pz, radius)) {
            placed = false;
        }
    }

    double x() {
        return px;
    }

    double y() {
        return py;
    }

    double z() {
        return pz;
    }

    /**
     * Reads back into the caches what the next {@link #update} on {@code model} will read: the
     * surroundings of the proxy (of the goal while it is not placed). Changes nothing the update
     * computes from: its planes are gathered afresh there.
     */
    void warmUp(CollisionModel model, double gx, double gy, double gz, double radius) {
        double x = placed ? px : gx, y = placed ? py : gy, z = placed ? pz : gz;
        if (surroundings != null && model instanceof ChunkModel chunked) {
            surroundings.gather(chunked, x, y, z, radius * (1 + SKIN), radius);
        } else {
            model.collide(x, y, z, radius * (1 + SKIN), contacts);
        }
    }

    /** Moves the proxy toward the goal (the device's position) and returns whether it is placed. */
    boolean update(CollisionModel model, double gx, double gy, double gz, double radius) {
        if (!placed) {
            if (penetrates(model, gx, gy, gz, radius)) {
                return false; // starting inside would trap the proxy; wait until the device is clear
            }
            px = gx;
            py = gy;
            pz = gz;
            placed = true;
            return true;
        }
        double tiny = 1e-9 * radius;
        slack = SETTLED * radius; // the planes come from GIMPACT, in floats
        ChunkModel sweeping = swept && surroundings != null && model instanceof ChunkModel chunked ? chunked : null;
        for (int m = 0; m < MAX_MOVES; m++) {
            double dx = gx - px, dy = gy - py, dz = gz - pz;
            if (dx * dx + dy * dy + dz * dz <= tiny * tiny) {
                break;
            }
            gatherPlanes(model, radius);
            constrain(dx, dy, dz);
            double len = Vec3.length(move[0], move[1], move[2]);
            if (len <= SETTLED * radius) {
                break;
            }
            double t;
            if (sweeping != null) {
                t = surroundings.sweep(sweeping, px, py, pz, move[0], move[1], move[2], radius, TOUCH * radius);
            } else {
                t = freeFraction(model, radius, len);
            }
            if (t == 1 && move[0] == dx && move[1] == dy && move[2] == dz) {
                px = gx; // nothing in the way: exactly on the device, no rounding residue for the spring
                py = gy;
                pz = gz;
                break;
            }
            px += t * move[0];
            py += t * move[1];
            pz += t * move[2];
        }
        return true;
    }

    /** The planes of the surfaces within the skin around the proxy, each facing its centre, the nearest first. */
    private void gatherPlanes(CollisionModel model, double radius) {
        double reach = radius * (1 + SKIN);
        ProxySurroundings s = surroundings != null ? surroundings : fromContacts;
        if (surroundings != null && model instanceof ChunkModel chunked) {
            planes = s.gather(chunked, px, py, pz, reach, radius);
        } else {
            planes = s.gather(contacts, model.collide(px, py, pz, reach, contacts), reach, radius);
        }
        copyPlanes(s, planes);
    }

    private void copyPlanes(ProxySurroundings s, int n) {
        planes = n;
        for (int k = 0; k < planes; k++) {
            ux[k] = s.ux(k);
            uy[k] = s.uy(k);
            uz[k] = s.uz(k);
            gap[k] = s.gap(k);
        }
    }

    /**
     * The motion closest to (dx, dy, dz) that keeps every plane's gap non-negative (u . m >= -gap):
     * the Euclidean projection onto the polyhedral set the planes bound, found as the first set of
     * one, two or three planes whose projection (m = d + sum lambda_i u_i on those planes) pushes
     * outward only (every lambda_i >= 0) and keeps every other plane's gap (the KKT conditions, so
     * it is the projection). Taking the most violated plane first and giving up at a third is not
     * enough: the faces around a vertex of a smooth mesh are three or more nearly coplanar planes,
     * and a long step (the device jumping ahead after a stall) stopped the proxy there while the
     * device went on, tilting the spring along the slide. No motion when no set qualifies.
     */
    private void constrain(double dx, double dy, double dz) {
        move[0] = dx;
        move[1] = dy;
        move[2] = dz;
        if (feasible()) {
            return;
        }
        for (int a = 0; a < planes; a++) {
            if (project(dx, dy, dz, a, -1, -1)) {
                return;
            }
        }
        for (int a = 0; a < planes; a++) {
            for (int b = a + 1; b < planes; b++) {
                if (project(dx, dy, dz, a, b, -1)) {
                    return;
                }
            }
        }
        for (int a = 0; a < planes; a++) {
            for (int b = a + 1; b < planes; b++) {
                for (int c = b + 1; c < planes; c++) {
                    if (project(dx, dy, dz, a, b, c)) {
                        return;
                    }
                }
            }
        }
        move[0] = move[1] = move[2] = 0;
    }

    /**
     * Projects d onto the planes a, b and c (b, c = -1 when fewer) into {@link #move}; true when the
     * projection pushes outward on each and keeps every gap, false (move undefined) otherwise.
     */
    private boolean project(double dx, double dy, double dz, int a, int b, int c) {
        int[] set = active;
        set[0] = a;
        set[1] = b;
        set[2] = c;
        int n = c >= 0 ? 3 : b >= 0 ? 2 : 1;
        // Gram system G lambda = r, r_i = -gap_i - u_i . d.
        double[] g = gram, r = rhs;
        for (int i = 0; i < n; i++) {
            int p = set[i];
            r[i] = -gap[p] - Vec3.dot(ux[p], uy[p], uz[p], dx, dy, dz);
            for (int j = 0; j < n; j++) {
                int q = set[j];
                g[3 * i + j] = Vec3.dot(ux[p], uy[p], uz[p], ux[q], uy[q], uz[q]);
            }
        }
        double l0, l1 = 0, l2 = 0;
        if (n == 1) {
            l0 = r[0];
        } else if (n == 2) {
            double det = g[0] * g[4] - g[1] * g[3];
            if (det < 1e-9) {
                return false; // parallel planes: a single one of them covers both
            }
            l0 = (r[0] * g[4] - g[1] * r[1]) / det;
            l1 = (g[0] * r[1] - g[3] * r[0]) / det;
        } else {
            double c00 = g[4] * g[8] - g[5] * g[7], c01 = g[5] * g[6] - g[3] * g[8], c02 = g[3] * g[7] - g[4] * g[6];
            double det = Vec3.dot(g[0], g[1], g[2], c00, c01, c02);
            if (det < 1e-9) {
                return false; // the three normals lie in one plane: a pair of them covers the three
            }
            l0 = (r[0] * c00 + r[1] * (g[2] * g[7] - g[1] * g[8]) + r[2] * (g[1] * g[5] - g[2] * g[4])) / det;
            l1 = (r[0] * c01 + r[1] * (g[0] * g[8] - g[2] * g[6]) + r[2] * (g[2] * g[3] - g[0] * g[5])) / det;
            l2 = (r[0] * c02 + r[1] * (g[1] * g[6] - g[0] * g[7]) + r[2] * (g[0] * g[4] - g[1] * g[3])) / det;
        }
        if (l0 < 0 || l1 < 0 || l2 < 0) {
            return false;
        }
        move[0] = dx + l0 * ux[a];
        move[1] = dy + l0 * uy[a];
        move[2] = dz + l0 * uz[a];
        if (n > 1) {
            move[0] += l1 * ux[b];
            move[1] += l1 * uy[b];
            move[2] += l1 * uz[b];
        }
        if (n > 2) {
            move[0] += l2 * ux[c];
            move[1] += l2 * uy[c];
            move[2] += l2 * uz[c];
        }
        return feasible();
    }

    /** Whether {@link #move} keeps every plane's gap, up to rounding. */
    private boolean feasible() {
        for (int k = 0; k < planes; k++) {
            if (ux[k] * move[0] + uy[k] * move[1] + uz[k] * move[2] + gap[k] < -slack) {
                return false;
            }
        }
        return true;
    }

    /** How much of {@link #move} the sphere can travel before it first overlaps the mesh: 1 when all of it. */
    private double freeFraction(CollisionModel model, double radius, double len) {
        int steps = Math.max(1, (int) Math.ceil(len / (STEP * radius)));
        double free = 0;
        for (int i = 1; i <= steps; i++) {
            double t = (double) i / steps;
            if (penetrates(model, px + t * move[0], py + t * move[1], pz + t * move[2], radius)) {
                double hit = t;
                for (int j = 0; j < BISECTIONS; j++) {
                    double mid = (free + hit) / 2;
                    if (penetrates(model, px + mid * move[0], py + mid * move[1], pz + mid * move[2], radius)) {
                        hit = mid;
                    } else {
                        free = mid;
                    }
                }
                return free;
            }
            free = t;
        }
        return 1;
    }

    private boolean penetrates(CollisionModel model, double x, double y, double z, double radius) {
        double touch = TOUCH * radius;
        if (surroundings != null && model instanceof ChunkModel chunked) {
            return surroundings.penetrates(chunked, x, y, z, radius, touch);
        }
        int n = model.collide(x, y, z, radius, contacts);
        for (int i = 0; i < n; i++) {
            if (contacts.overlap(i, radius) > touch) {
                return true;
            }
        }
        return false;
    }
}
