package org.teddyx.haptics.collision;

import org.teddyx.mesh.Vec3;

/**
 * The contact ode4j's GIMPACT reports for a sphere and one triangle of an {@link OdeChunk},
 * computed by its steps on its very floats (in double), so that a search of our own can measure
 * triangles without running ode4j's narrow phase: the thesis model's {@code haptics.ForceShapingFaces}
 * picks its leaders by this depth, and the {@code haptics.VirtualProxy} finds the surfaces around it by it.
 *
 * <p>GIMPACT's steps (its sphere-triangle test): the face plane's signed distance, no contact beyond
 * the radius on either side; the edge planes (outward: edge direction cross face normal, each
 * through its first corner), no contact when the centre lies beyond the radius outside any; when
 * it lies outside none the centre is over the triangle and the depth is {@code r - plane distance}
 * (so {@code r} plus the distance behind, once behind it), the separating direction the face
 * normal; otherwise the edge plane it lies farthest outside of names the edge whose closest point
 * gives the depth {@code r - distance}, the separating direction from that point to the centre.
 */
public final class GimpactDepth {
    /** Where {@link #depth} writes the face normal, and where the separating direction. */
    public static final int FACE_NORMAL = 0, SEPARATION = 3;

    private GimpactDepth() {
    }

    /**
     * The depth GIMPACT reports for the sphere of radius {@code r} at (px, py, pz) against triangle
     * {@code i} of {@code chunk} (ode4j's frame), or NaN when it reports no contact. When there is
     * one, writes the triangle's unit face normal at {@code out[FACE_NORMAL..+3)} and the unit
     * direction from the contact's closest point to the centre at {@code out[SEPARATION..+3)}
     * (the face normal, negated once the centre is behind the face; where the centre lies on the
     * edge itself, that edge's plane normal, as GIMPACT takes). The distance from the centre to
     * that closest point is {@code |r - depth|}.
     */
    public static double depth(OdeChunk chunk, int i, double px, double py, double pz, double r, double[] out) {
        float[] v = chunk.vertices(), pl = chunk.planes();
        int[] corners = chunk.corners();
        int a = 3 * corners[3 * i], b = 3 * corners[3 * i + 1], c = 3 * corners[3 * i + 2], k = 12 * i;
        double ax = v[a], ay = v[a + 1], az = v[a + 2];
        double nx = pl[k], ny = pl[k + 1], nz = pl[k + 2];
        if (nx == 0 && ny == 0 && nz == 0) {
            return Double.NaN; // degenerate: GIMPACT finds no normal either
        }
        double plane = nx * (px - ax) + ny * (py - ay) + nz * (pz - az);
        if (plane > r || plane < -r) {
            return Double.NaN;
        }
        double bx = v[b], by = v[b + 1], bz = v[b + 2];
        double cx = v[c], cy = v[c + 1], cz = v[c + 2];
        double out0 = pl[k + 3] * (px - ax) + pl[k + 4] * (py - ay) + pl[k + 5] * (pz - az);
        double out1 = pl[k + 6] * (px - bx) + pl[k + 7] * (py - by) + pl[k + 8] * (pz - bz);
        double out2 = pl[k + 9] * (px - cx) + pl[k + 10] * (py - cy) + pl[k + 11] * (pz - cz);
        if (out0 > r || out1 > r || out2 > r) {
            return Double.NaN;
        }
        out[FACE_NORMAL] = nx;
        out[FACE_NORMAL + 1] = ny;
        out[FACE_NORMAL + 2] = nz;
        // GIMPACT's "most edge": the edge plane the centre lies farthest outside of, if any.
        double e1x, e1y, e1z, e2x, e2y, e2z;
        int edge;
        if (out0 > 0 && out0 >= out1 && out0 >= out2) {
            e1x = ax; e1y = ay; e1z = az; e2x = bx; e2y = by; e2z = bz;
            edge = 0;
        } else if (out1 > 0 && out1 > out0 && out1 >= out2) {
            e1x = bx; e1y = by; e1z = bz; e2x = cx; e2y = cy; e2z = cz;
            edge = 1;
        } else if (out2 > 0 && out2 > out0 && out2 > out1) {
            e1x = cx; e1y = cy; e1z = cz; e2x = ax; e2y = ay; e2z = az;
            edge = 2;
        } else {
            double side = plane >= 0 ? 1 : -1;
            out[SEPARATION] = side * nx;
            out[SEPARATION + 1] = side * ny;
            out[SEPARATION + 2] = side * nz;
            return r - plane; // over the triangle
        }
        double dx = e2x - e1x, dy = e2y - e1y, dz = e2z - e1z;
        double along = ((px - e1x) * dx + (py - e1y) * dy + (pz - e1z) * dz) / Vec3.lengthSquared(dx, dy, dz);
        along = Math.max(0, Math.min(1, along));
        double qx = px - (e1x + along * dx), qy = py - (e1y + along * dy), qz = pz - (e1z + along * dz);
        double distance = Vec3.length(qx, qy, qz);
        if (distance > r) {
            return Double.NaN;
        }
        if (distance > 0) {
            out[SEPARATION] = qx / distance;
            out[SEPARATION + 1] = qy / distance;
            out[SEPARATION + 2] = qz / distance;
        } else {
            int e = k + 3 + 3 * edge;
            out[SEPARATION] = pl[e];
            out[SEPARATION + 1] = pl[e + 1];
            out[SEPARATION + 2] = pl[e + 2];
        }
        return r - distance;
    }
}
