package org.teddyx.sculpt;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/** Small triangle geometry for the sculpting passes, writing into destination arrays (no allocation); the nearest point of a triangle is {@link org.teddyx.geometry.remesh.TrianglePoints}. */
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
}
