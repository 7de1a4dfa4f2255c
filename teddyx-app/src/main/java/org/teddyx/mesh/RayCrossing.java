package org.teddyx.mesh;

/** Where a ray crosses one triangle of a mesh (Moeller and Trumbore, 1997). */
public final class RayCrossing {
    private RayCrossing() {}

    /**
     * The ray parameter at which the ray from ({@code ox}, {@code oy}, {@code oz}) along
     * {@code d} crosses triangle {@code t} (a distance when {@code d} is a unit vector; negative
     * behind the origin), or {@code NaN} when it misses the triangle or runs parallel to it.
     */
    public static double along(TriangleMesh mesh, int t, double ox, double oy, double oz, double[] d) {
        int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
        double e1x = mesh.x(b) - mesh.x(a), e1y = mesh.y(b) - mesh.y(a), e1z = mesh.z(b) - mesh.z(a);
        double e2x = mesh.x(c) - mesh.x(a), e2y = mesh.y(c) - mesh.y(a), e2z = mesh.z(c) - mesh.z(a);
        double px = d[1] * e2z - d[2] * e2y, py = d[2] * e2x - d[0] * e2z, pz = d[0] * e2y - d[1] * e2x;
        double det = e1x * px + e1y * py + e1z * pz;
        if (det == 0) {
            return Double.NaN;
        }
        double inv = 1 / det;
        double sx = ox - mesh.x(a), sy = oy - mesh.y(a), sz = oz - mesh.z(a);
        double u = (sx * px + sy * py + sz * pz) * inv;
        if (u < 0 || u > 1) {
            return Double.NaN;
        }
        double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
        double v = (d[0] * qx + d[1] * qy + d[2] * qz) * inv;
        if (v < 0 || u + v > 1) {
            return Double.NaN;
        }
        return (e2x * qx + e2y * qy + e2z * qz) * inv;
    }
}
