package org.teddyx.sculpt;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/** Small triangle geometry for the sculpting passes, writing into destination arrays (no allocation). */
final class Triangles {
    private Triangles() {}

    /** (w - p) x (o - p) for the triangle (p, w, o) with its first corner given by its coordinates. */
    static void cross(HalfEdgeMesh mesh, double px, double py, double pz, int w, int o, double[] out) {
        double ux = mesh.x(w) - px, uy = mesh.y(w) - py, uz = mesh.z(w) - pz;
        double vx = mesh.x(o) - px, vy = mesh.y(o) - py, vz = mesh.z(o) - pz;
        out[0] = uy * vz - uz * vy;
        out[1] = uz * vx - ux * vz;
        out[2] = ux * vy - uy * vx;
    }

    static double dot(double[] u, double[] v) {
        return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    }

    static double norm(double[] u) {
        return Math.sqrt(dot(u, u));
    }

    /**
     * The point of triangle (a, b, c) nearest to q, into {@code out}; the corners are offsets
     * into {@code xyz}. Ericson's region tests (Real-Time Collision Detection, 5.1.5).
     */
    static void closestPoint(double[] xyz, int a, int b, int c, double[] q, double[] out) {
        double abx = xyz[b] - xyz[a], aby = xyz[b + 1] - xyz[a + 1], abz = xyz[b + 2] - xyz[a + 2];
        double acx = xyz[c] - xyz[a], acy = xyz[c + 1] - xyz[a + 1], acz = xyz[c + 2] - xyz[a + 2];
        double apx = q[0] - xyz[a], apy = q[1] - xyz[a + 1], apz = q[2] - xyz[a + 2];
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        if (d1 <= 0 && d2 <= 0) {
            set(out, xyz, a, 0, 0, 0, 0);
            return;
        }
        double bpx = q[0] - xyz[b], bpy = q[1] - xyz[b + 1], bpz = q[2] - xyz[b + 2];
        double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) {
            set(out, xyz, b, 0, 0, 0, 0);
            return;
        }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            set(out, xyz, a, d1 / (d1 - d3), abx, aby, abz);
            return;
        }
        double cpx = q[0] - xyz[c], cpy = q[1] - xyz[c + 1], cpz = q[2] - xyz[c + 2];
        double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) {
            set(out, xyz, c, 0, 0, 0, 0);
            return;
        }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            set(out, xyz, a, d2 / (d2 - d6), acx, acy, acz);
            return;
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
            double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            set(out, xyz, b, t, xyz[c] - xyz[b], xyz[c + 1] - xyz[b + 1], xyz[c + 2] - xyz[b + 2]);
            return;
        }
        double denom = 1 / (va + vb + vc);
        double s = vb * denom, t = vc * denom;
        out[0] = xyz[a] + s * abx + t * acx;
        out[1] = xyz[a + 1] + s * aby + t * acy;
        out[2] = xyz[a + 2] + s * abz + t * acz;
    }

    /** out = corner p + s u. */
    private static void set(double[] out, double[] xyz, int p, double s, double ux, double uy, double uz) {
        out[0] = xyz[p] + s * ux;
        out[1] = xyz[p + 1] + s * uy;
        out[2] = xyz[p + 2] + s * uz;
    }
}
