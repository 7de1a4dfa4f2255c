package org.teddyx.feel;

import org.teddyx.mesh.TriangleMesh;

/** The first crossing of a ray with a mesh, by brute force over its triangles (Moeller and Trumbore, 1997). */
final class Raycast {
    private Raycast() {}

    /**
     * The distance along unit direction {@code d} from {@code o} to the nearest triangle the ray
     * crosses (mesh units), or {@code NaN} when it crosses none.
     */
    static double firstHit(TriangleMesh mesh, double[] o, double[] d) {
        double best = Double.NaN;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
            double e1x = mesh.x(b) - mesh.x(a), e1y = mesh.y(b) - mesh.y(a), e1z = mesh.z(b) - mesh.z(a);
            double e2x = mesh.x(c) - mesh.x(a), e2y = mesh.y(c) - mesh.y(a), e2z = mesh.z(c) - mesh.z(a);
            double px = d[1] * e2z - d[2] * e2y, py = d[2] * e2x - d[0] * e2z, pz = d[0] * e2y - d[1] * e2x;
            double det = e1x * px + e1y * py + e1z * pz;
            if (det == 0) {
                continue;
            }
            double inv = 1 / det;
            double sx = o[0] - mesh.x(a), sy = o[1] - mesh.y(a), sz = o[2] - mesh.z(a);
            double u = (sx * px + sy * py + sz * pz) * inv;
            if (u < 0 || u > 1) {
                continue;
            }
            double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
            double v = (d[0] * qx + d[1] * qy + d[2] * qz) * inv;
            if (v < 0 || u + v > 1) {
                continue;
            }
            double dist = (e2x * qx + e2y * qy + e2z * qz) * inv;
            if (dist > 0 && !(dist >= best)) {
                best = dist;
            }
        }
        return best;
    }
}
