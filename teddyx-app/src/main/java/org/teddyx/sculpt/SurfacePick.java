package org.teddyx.sculpt;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * Where a ray first meets the surface from outside (for the mouse in mouse mode: the ray through
 * the pointer): the nearest front-facing triangle it crosses, by the Moeller-Trumbore test (1997)
 * over every triangle. A brute-force pass costs about a millisecond at 100k triangles, once per
 * sculpting step, which is less than keeping a hierarchy up to date under the edits.
 */
final class SurfacePick {
    private SurfacePick() {}

    /**
     * The ray parameter t of the first front-facing hit of origin + t dir (t > 0), or NaN when
     * the ray misses the figure.
     */
    static double cast(HalfEdgeMesh mesh, double ox, double oy, double oz, double dx, double dy, double dz) {
        double best = Double.NaN;
        for (int f = 0, n = mesh.faceSlots(); f < n; f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            int h = mesh.faceHalfEdge(f);
            int a = mesh.origin(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
            double e1x = mesh.x(b) - mesh.x(a), e1y = mesh.y(b) - mesh.y(a), e1z = mesh.z(b) - mesh.z(a);
            double e2x = mesh.x(c) - mesh.x(a), e2y = mesh.y(c) - mesh.y(a), e2z = mesh.z(c) - mesh.z(a);
            double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
            double det = e1x * px + e1y * py + e1z * pz;
            if (!(det > 0)) {
                continue; // seen from behind, or edge-on: det = -dir . (e1 x e2), positive when the face faces the ray
            }
            double inv = 1 / det;
            double tx = ox - mesh.x(a), ty = oy - mesh.y(a), tz = oz - mesh.z(a);
            double u = (tx * px + ty * py + tz * pz) * inv;
            if (u < 0 || u > 1) {
                continue;
            }
            double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
            double v = (dx * qx + dy * qy + dz * qz) * inv;
            if (v < 0 || u + v > 1) {
                continue;
            }
            double t = (e2x * qx + e2y * qy + e2z * qz) * inv;
            if (t > 0 && !(t >= best)) {
                best = t;
            }
        }
        return best;
    }
}
