package org.teddyx.haptics;

/**
 * A god-object (Zilles and Salisbury 1995) with a sphere for a proxy (Ruspini, Kolarov and
 * Khatib 1997; CHAI3D's finger proxy). The proxy follows the device but never enters the mesh:
 * each tick it moves toward the device's position as far as it can, sliding along the surfaces it
 * touches, and a spring pulls the device to it. Because every step of the way is checked, a fast
 * push or a part thinner than the cursor cannot carry it through to the far side, as it carries a
 * penalty force.
 *
 * <p>Everything here is in the mesh's frame and units. The surfaces it touches are taken where
 * ode4j says they are: a contact's closest point is the sphere centre moved {@code r - depth}
 * along the reported normal, and the constraint is the plane through it facing the centre.
 */
final class VirtualProxy {
    /** Constraints are gathered within this fraction of the radius beyond touching. */
    static final double SKIN = 0.05;
    /** Overlaps below this fraction of the radius count as touching: GIMPACT computes in floats. */
    static final double TOUCH = 1e-3;
    /** Steps along a path are at most this fraction of the radius, so no surface slips between two. */
    static final double STEP = 0.5;
    private static final int MAX_PLANES = 32;
    private static final int MAX_MOVES = 4;
    private static final int BISECTIONS = 12;

    private final Contacts contacts;
    private final double[] ux = new double[MAX_PLANES], uy = new double[MAX_PLANES], uz = new double[MAX_PLANES];
    private final double[] gap = new double[MAX_PLANES];
    private final double[] move = new double[3];
    private int planes;
    private boolean placed;
    private double px, py, pz;

    VirtualProxy(Contacts scratch) {
        this.contacts = scratch;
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
        for (int m = 0; m < MAX_MOVES; m++) {
            double dx = gx - px, dy = gy - py, dz = gz - pz;
            if (dx * dx + dy * dy + dz * dz <= tiny * tiny) {
                break;
            }
            gatherPlanes(model, radius);
            constrain(dx, dy, dz);
            double len = Math.sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]);
            if (len <= tiny) {
                break;
            }
            double t = freeFraction(model, radius, len);
            if (t == 1 && move[0] == dx && move[1] == dy && move[2] == dz) {
                px = gx; // nothing in the way: exactly on the device, no rounding residue for the spring
                py = gy;
                pz = gz;
                break;
            }
            px += t * move[0];
            py += t * move[1];
            pz += t * move[2];
            if (t == 1) {
                break; // went as far as these constraints allow
            }
        }
        return true;
    }

    /** The planes of the surfaces within the skin around the proxy, each facing its centre. */
    private void gatherPlanes(CollisionModel model, double radius) {
        planes = 0;
        int n = model.collide(px, py, pz, radius * (1 + SKIN), contacts);
        double reach = radius * (1 + SKIN);
        for (int i = 0; i < n; i++) {
            double sign = -contacts.towardSurface(i, reach);
            double x = sign * contacts.nx(i), y = sign * contacts.ny(i), z = sign * contacts.nz(i);
            double g = Math.abs(reach - contacts.depth(i)) - radius;
            int k = 0;
            while (k < planes && ux[k] * x + uy[k] * y + uz[k] * z < 1 - 1e-6) {
                k++;
            }
            if (k < planes) {
                gap[k] = Math.min(gap[k], g);
            } else if (planes < MAX_PLANES) {
                ux[planes] = x;
                uy[planes] = y;
                uz[planes] = z;
                gap[planes++] = g;
            }
        }
    }

    /**
     * The motion closest to (dx, dy, dz) that keeps every plane's gap non-negative (u . m >= -gap):
     * the god-object's projection onto the most violated plane, then onto the line where it meets
     * the next violated one, and no motion when a third is still violated (a corner).
     */
    private void constrain(double dx, double dy, double dz) {
        move[0] = dx;
        move[1] = dy;
        move[2] = dz;
        int a = mostViolated(-1, -1);
        if (a < 0) {
            return;
        }
        double s = ux[a] * dx + uy[a] * dy + uz[a] * dz + gap[a];
        move[0] = dx - s * ux[a];
        move[1] = dy - s * uy[a];
        move[2] = dz - s * uz[a];
        int b = mostViolated(a, -1);
        if (b < 0) {
            return;
        }
        // On both planes: m = d + alpha u_a + beta u_b with u_a . m = -gap_a and u_b . m = -gap_b.
        double c = ux[a] * ux[b] + uy[a] * uy[b] + uz[a] * uz[b];
        double det = 1 - c * c;
        if (det < 1e-9) {
            return; // parallel planes: the first projection satisfies both up to their gaps
        }
        double ra = -gap[a] - (ux[a] * dx + uy[a] * dy + uz[a] * dz);
        double rb = -gap[b] - (ux[b] * dx + uy[b] * dy + uz[b] * dz);
        double alpha = (ra - c * rb) / det, beta = (rb - c * ra) / det;
        move[0] = dx + alpha * ux[a] + beta * ux[b];
        move[1] = dy + alpha * uy[a] + beta * uy[b];
        move[2] = dz + alpha * uz[a] + beta * uz[b];
        if (mostViolated(a, b) >= 0) {
            move[0] = move[1] = move[2] = 0;
        }
    }

    private int mostViolated(int skipA, int skipB) {
        int worst = -1;
        double worstValue = 0;
        for (int k = 0; k < planes; k++) {
            if (k == skipA || k == skipB) {
                continue;
            }
            double v = ux[k] * move[0] + uy[k] * move[1] + uz[k] * move[2] + gap[k];
            if (v < worstValue - 1e-12) {
                worstValue = v;
                worst = k;
            }
        }
        return worst;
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
        int n = model.collide(x, y, z, radius, contacts);
        double touch = TOUCH * radius;
        for (int i = 0; i < n; i++) {
            if (contacts.overlap(i, radius) > touch) {
                return true;
            }
        }
        return false;
    }
}
