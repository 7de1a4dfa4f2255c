package org.teddyx.haptics.collision;

import org.teddyx.mesh.Vec3;

/**
 * Bounds of a whole chunk's triangles ({@link OdeChunk}), in ode4j's frame: a sphere, the cone of
 * their face normals and the slab across the cone's axis their corners lie in, the same three a
 * run of the chunk has ({@link OdeChunk#subSpheres()}, {@link OdeChunk#subCones()},
 * {@link OdeChunk#subSlabs()}). A {@link ChunkModel} keeps those of all its chunks side by side in
 * one array, so that a search can pass over a chunk, or group it whole, on one short read of that
 * array instead of bounding each of its runs from the chunk's own arrays (docs/haptics.md, "Where
 * the tick's time goes").
 */
public final class ChunkBounds {
    /** Doubles per chunk: centre x y z, radius; cone axis x y z, cosine and sine of its half-angle; slab. */
    public static final int STRIDE = 10;
    /** Offsets within a chunk's {@link #STRIDE} doubles. */
    public static final int RADIUS = 3, AXIS = 4, COS = 7, SIN = 8, SLAB = 9;

    private ChunkBounds() {
    }

    /**
     * The bounds of the chunk of vertices {@code v}, corners {@code corners} and face normals
     * {@code planes} ({@link OdeChunk#planes()}), rounded up so that they hold every corner as
     * computed in double.
     */
    static double[] of(float[] v, int[] corners, float[] planes) {
        double[] b = new double[STRIDE];
        int n = corners.length / 3;
        double cx = 0, cy = 0, cz = 0;
        for (int c : corners) {
            cx += v[3 * c];
            cy += v[3 * c + 1];
            cz += v[3 * c + 2];
        }
        cx /= corners.length;
        cy /= corners.length;
        cz /= corners.length;
        double r2 = 0;
        for (int c : corners) {
            r2 = Math.max(r2, Vec3.lengthSquared(v[3 * c] - cx, v[3 * c + 1] - cy, v[3 * c + 2] - cz));
        }
        double radius = Math.sqrt(r2) * (1 + 1e-6) + 1e-9;
        b[0] = cx;
        b[1] = cy;
        b[2] = cz;
        b[RADIUS] = radius;
        OdeChunk.cone(planes, 0, n, b, AXIS);
        double slab = 0;
        for (int c : corners) {
            slab = Math.max(slab, Math.abs(b[AXIS] * (v[3 * c] - cx) + b[AXIS + 1] * (v[3 * c + 1] - cy) + b[AXIS + 2] * (v[3 * c + 2] - cz)));
        }
        b[SLAB] = slab * (1 + 1e-6) + 1e-6 * radius;
        return b;
    }

    /**
     * A lower bound of the distance from (px, py, pz) to the triangles of the chunk whose bounds
     * start at {@code b[at]}: they lie within its sphere and its slab, so within the cylinder of
     * the sphere's radius around the slab's axis, as thick as the slab; the distance to that
     * cylinder (as {@code haptics.ProxySurroundings} bounds a run).
     */
    public static double distanceBelow(double[] b, int at, double px, double py, double pz) {
        double dx = px - b[at], dy = py - b[at + 1], dz = pz - b[at + 2];
        double h = b[at + AXIS] * dx + b[at + AXIS + 1] * dy + b[at + AXIS + 2] * dz;
        double lateral = Math.sqrt(Math.max(0, dx * dx + dy * dy + dz * dz - h * h)) - b[at + RADIUS];
        double across = Math.abs(h) - b[at + SLAB];
        return lateral > 0 ? across > 0 ? Math.sqrt(lateral * lateral + across * across) : lateral : Math.max(across, 0);
    }

    /**
     * An upper bound of the depth GIMPACT reports for the sphere of radius {@code r} at
     * (px, py, pz) against any triangle within the sphere (centre c, radius {@code rad}), the cone
     * (axis a, cosine and sine of its half-angle) and the slab given, or at most 0 when none can
     * touch. In front of every triangle (the cone and sphere show it) none is deeper than {@code r}
     * less the distance to the cylinder the sphere and slab bound; otherwise GIMPACT may report
     * {@code r} plus the distance behind, so the bound is {@code r} plus the farthest they reach.
     * Rounded up by {@code 1e-9 r}. The thesis model's bound of a run and of a chunk.
     */
    public static double depthAbove(double cx, double cy, double cz, double rad, double ax, double ay, double az, double cosHalf,
            double sinHalf, double slab, double px, double py, double pz, double r) {
        double dx = px - cx, dy = py - cy, dz = pz - cz;
        double d2 = Vec3.lengthSquared(dx, dy, dz);
        if (d2 > (r + rad) * (r + rad)) {
            return 0;
        }
        double d = Math.sqrt(d2);
        // In front of every triangle: (p - c) within 90 degrees less the half-angle of the axis,
        // by a margin that covers the triangles' offsets from the centre.
        double cosAxis = d > 0 ? Vec3.dot(ax, ay, az, dx, dy, dz) / d : -1;
        double sinAxis = Math.sqrt(Math.max(0, 1 - cosAxis * cosAxis));
        double cosTotal = cosAxis * cosHalf - sinAxis * sinHalf;
        boolean inFront = cosAxis > 0 && cosHalf > 0 && d * cosTotal > rad + 1e-9 * r;
        double upper;
        if (inFront) {
            // Within the slab across the axis and within the sphere: the centre is at least
            // (h - slab) from them along the axis and (q - rad) across.
            double height = d * cosAxis, q = d * sinAxis;
            double along = Math.max(0, height - slab), across = Math.max(0, q - rad);
            upper = r - Math.max(Math.max(0, d - rad), Math.sqrt(along * along + across * across));
        } else {
            upper = r + d + rad;
        }
        return upper + 1e-9 * r;
    }

    /**
     * Whether the cone (cosine and sine of its half-angle, its axis at cosine {@code cosAxis} from
     * a direction) lies wholly within the angle of cosine {@code cosAngle} and sine
     * {@code sinAngle} of that direction, by a margin for rounding: cos(axis angle) >=
     * cos(angle - half).
     */
    public static boolean coneWithin(double cosAxis, double cosHalf, double sinHalf, double cosAngle, double sinAngle) {
        return cosHalf > cosAngle && cosAxis >= cosAngle * cosHalf + sinAngle * sinHalf + 1e-9;
    }
}
