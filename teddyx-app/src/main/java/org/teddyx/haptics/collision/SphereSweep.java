package org.teddyx.haptics.collision;

import org.teddyx.mesh.Vec3;

/**
 * When a sphere moving along a straight line first comes within its radius of a triangle: the
 * moving-sphere test of Ericson's "Real-Time Collision Detection" (section 5.5), solved in closed
 * form. The points within {@code rho} of a triangle are the union of a slab over the
 * face, a cylinder around each edge and a ball around each corner; the centre's line enters that
 * union where it enters the first of them. The face's slab can be entered only through its top or
 * bottom face (its side walls lie within the edge cylinders), an edge's cylinder only across its
 * side while the centre is alongside the edge (beyond an end the corner's ball is met first), so
 * each piece is one linear or quadratic equation. Static; allocates nothing.
 *
 * <p>A sphere that already overlaps the triangle at the start is stopped there only if the move
 * takes it nearer: the distance from a moving point to a convex set is convex in time, so a move
 * that starts away from the triangle never comes nearer, and a proxy left a little inside by
 * rounding may leave.
 */
public final class SphereSweep {
    /** What {@link #timeOfImpact} returns when the sphere does not meet the triangle within the move. */
    public static final double NONE = Double.POSITIVE_INFINITY;
    /**
     * An edge and a motion whose directions are this close (squared sine) are taken as parallel:
     * the centre then comes alongside the edge through a corner's ball, and the cylinder's equation
     * would be lost in rounding. What is missed is a sideways drift below a millionth of the move.
     */
    private static final double PARALLEL = 1e-12;

    private SphereSweep() {
    }

    /**
     * The first fraction {@code t} of the move (dx, dy, dz) at which the sphere of radius
     * {@code rho} centred at (px, py, pz) + t (dx, dy, dz) touches triangle {@code i} of
     * {@code chunk} (ode4j's frame, its floats), or {@link #NONE}; {@code corners} is the caller's
     * scratch of nine.
     */
    public static double timeOfImpact(OdeChunk chunk, int i, double px, double py, double pz, double dx, double dy, double dz,
            double rho, double[] corners) {
        float[] v = chunk.vertices();
        int[] c = chunk.corners();
        for (int k = 0; k < 3; k++) {
            int at = 3 * c[3 * i + k];
            corners[3 * k] = v[at];
            corners[3 * k + 1] = v[at + 1];
            corners[3 * k + 2] = v[at + 2];
        }
        return timeOfImpact(corners, px, py, pz, dx, dy, dz, rho);
    }

    /**
     * The first fraction {@code t} in [0, 1] of the move (dx, dy, dz) at which the sphere of
     * radius {@code rho} centred at (px, py, pz) + t (dx, dy, dz) touches the triangle whose
     * corners are {@code tri[0..9)}, or {@link #NONE}. 0 when the sphere overlaps it at the start
     * and the move takes it nearer; {@link #NONE} when it overlaps and the move does not.
     */
    public static double timeOfImpact(double[] tri, double px, double py, double pz, double dx, double dy, double dz, double rho) {
        double ax = tri[0], ay = tri[1], az = tri[2], bx = tri[3], by = tri[4], bz = tri[5], cx = tri[6], cy = tri[7], cz = tri[8];
        double dd = Vec3.lengthSquared(dx, dy, dz);
        double ux = bx - ax, uy = by - ay, uz = bz - az, wx = cx - ax, wy = cy - ay, wz = cz - az;
        double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
        double nn = Vec3.lengthSquared(nx, ny, nz);
        // First the cheap test that passes over most triangles near a sliding sphere: all of the
        // move farther than rho from the triangle's plane on one side (the distance to the plane,
        // times |n|, compared squared, with no root).
        double h0 = nx * (px - ax) + ny * (py - ay) + nz * (pz - az), h1 = h0 + Vec3.dot(nx, ny, nz, dx, dy, dz);
        if ((h0 > 0) == (h1 > 0) && Math.min(h0 * h0, h1 * h1) > rho * rho * nn * (1 + 1e-9)) {
            return NONE;
        }
        double start = startDistanceSquared(tri, px, py, pz, dx, dy, dz);
        if (Math.abs(start) <= rho * rho) {
            return start < 0 ? 0 : NONE; // negative: overlapping and going nearer
        }
        if (!(dd > 0)) {
            return NONE;
        }
        // The face: its slab's top (or bottom) plane, where the centre is over the triangle.
        double nl = Math.sqrt(nn);
        if (nl > 0) {
            nx /= nl;
            ny /= nl;
            nz /= nl;
            double h = nx * (px - ax) + ny * (py - ay) + nz * (pz - az), hd = Vec3.dot(nx, ny, nz, dx, dy, dz);
            double side = h > 0 ? rho : -rho;
            if (Math.abs(h) > rho && h * hd < 0) {
                double t = (side - h) / hd;
                if (t <= 1) {
                    double sx = px + t * dx - side * nx, sy = py + t * dy - side * ny, sz = pz + t * dz - side * nz;
                    if (over(ax, ay, az, bx, by, bz, sx, sy, sz, nx, ny, nz) && over(bx, by, bz, cx, cy, cz, sx, sy, sz, nx, ny, nz)
                            && over(cx, cy, cz, ax, ay, az, sx, sy, sz, nx, ny, nz)) {
                        return Math.max(0, t); // before it the centre is farther than rho from the plane itself
                    }
                }
            }
        }
        double first = NONE;
        first = Math.min(first, edge(ax, ay, az, bx, by, bz, px, py, pz, dx, dy, dz, dd, rho));
        first = Math.min(first, edge(bx, by, bz, cx, cy, cz, px, py, pz, dx, dy, dz, dd, rho));
        first = Math.min(first, edge(cx, cy, cz, ax, ay, az, px, py, pz, dx, dy, dz, dd, rho));
        first = Math.min(first, corner(ax, ay, az, px, py, pz, dx, dy, dz, dd, rho));
        first = Math.min(first, corner(bx, by, bz, px, py, pz, dx, dy, dz, dd, rho));
        first = Math.min(first, corner(cx, cy, cz, px, py, pz, dx, dy, dz, dd, rho));
        return first;
    }

    /** Whether (sx, sy, sz) in the plane of normal n lies on the inner side of edge e -> f (or on it). */
    private static boolean over(double ex, double ey, double ez, double fx, double fy, double fz, double sx, double sy, double sz,
            double nx, double ny, double nz) {
        double gx = fx - ex, gy = fy - ey, gz = fz - ez, hx = sx - ex, hy = sy - ey, hz = sz - ez;
        return nx * (gy * hz - gz * hy) + ny * (gz * hx - gx * hz) + nz * (gx * hy - gy * hx) >= 0;
    }

    /**
     * Where the centre enters the cylinder of radius rho around edge e -> f while alongside the
     * edge, or {@link #NONE}: |(m + t d) x g|^2 = rho^2 |g|^2 for m = p - e, g = f - e.
     */
    private static double edge(double ex, double ey, double ez, double fx, double fy, double fz, double px, double py, double pz,
            double dx, double dy, double dz, double dd, double rho) {
        double gx = fx - ex, gy = fy - ey, gz = fz - ez, mx = px - ex, my = py - ey, mz = pz - ez;
        double gg = Vec3.lengthSquared(gx, gy, gz), md = Vec3.dot(mx, my, mz, gx, gy, gz), dg = Vec3.dot(dx, dy, dz, gx, gy, gz);
        double a = gg * dd - dg * dg;
        if (!(gg > 0) || a <= PARALLEL * gg * dd) {
            return NONE;
        }
        double b = gg * Vec3.dot(mx, my, mz, dx, dy, dz) - md * dg;
        double c = gg * Vec3.lengthSquared(mx, my, mz) - md * md - rho * rho * gg;
        if (c <= 0 || b >= 0) {
            return NONE; // already within the infinite cylinder (beyond an end: a corner's ball comes first), or not nearing it
        }
        double disc = b * b - a * c;
        if (disc < 0) {
            return NONE;
        }
        double t = (-b - Math.sqrt(disc)) / a;
        double s = md + t * dg;
        return t <= 1 && s >= 0 && s <= gg ? t : NONE;
    }

    /** Where the centre enters the ball of radius rho around corner v, or {@link #NONE}. */
    private static double corner(double vx, double vy, double vz, double px, double py, double pz, double dx, double dy, double dz,
            double dd, double rho) {
        double mx = px - vx, my = py - vy, mz = pz - vz;
        double b = Vec3.dot(mx, my, mz, dx, dy, dz), c = mx * mx + my * my + mz * mz - rho * rho;
        if (c <= 0 || b >= 0) {
            return NONE;
        }
        double disc = b * b - dd * c;
        if (disc < 0) {
            return NONE;
        }
        double t = (-b - Math.sqrt(disc)) / dd;
        return t <= 1 ? t : NONE;
    }

    /**
     * The squared distance from (px, py, pz) to the triangle, by Ericson's walk of its Voronoi
     * regions (5.1.5), negated when the move (dx, dy, dz) takes the point nearer to its closest point.
     */
    static double startDistanceSquared(double[] tri, double px, double py, double pz, double dx, double dy, double dz) {
        double ax = tri[0], ay = tri[1], az = tri[2], bx = tri[3], by = tri[4], bz = tri[5], cx = tri[6], cy = tri[7], cz = tri[8];
        double abx = bx - ax, aby = by - ay, abz = bz - az, acx = cx - ax, acy = cy - ay, acz = cz - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = Vec3.dot(abx, aby, abz, apx, apy, apz), d2 = Vec3.dot(acx, acy, acz, apx, apy, apz);
        double qx, qy, qz;
        double bpx = px - bx, bpy = py - by, bpz = pz - bz;
        double d3 = Vec3.dot(abx, aby, abz, bpx, bpy, bpz), d4 = Vec3.dot(acx, acy, acz, bpx, bpy, bpz);
        double cpx = px - cx, cpy = py - cy, cpz = pz - cz;
        double d5 = Vec3.dot(abx, aby, abz, cpx, cpy, cpz), d6 = Vec3.dot(acx, acy, acz, cpx, cpy, cpz);
        double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
        if (d1 <= 0 && d2 <= 0) {
            qx = ax; qy = ay; qz = az;
        } else if (d3 >= 0 && d4 <= d3) {
            qx = bx; qy = by; qz = bz;
        } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            qx = ax + v * abx; qy = ay + v * aby; qz = az + v * abz;
        } else if (d6 >= 0 && d5 <= d6) {
            qx = cx; qy = cy; qz = cz;
        } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            qx = ax + w * acx; qy = ay + w * acy; qz = az + w * acz;
        } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            qx = bx + w * (cx - bx); qy = by + w * (cy - by); qz = bz + w * (cz - bz);
        } else {
            double denom = 1 / (va + vb + vc), v = vb * denom, w = vc * denom;
            qx = ax + abx * v + acx * w; qy = ay + aby * v + acy * w; qz = az + abz * v + acz * w;
        }
        double ex = px - qx, ey = py - qy, ez = pz - qz;
        double d = Vec3.lengthSquared(ex, ey, ez);
        return ex * dx + ey * dy + ez * dz < 0 ? -d : d;
    }
}
