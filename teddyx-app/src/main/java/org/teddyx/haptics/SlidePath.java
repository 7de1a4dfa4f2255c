package org.teddyx.haptics;

import java.util.Arrays;
import org.teddyx.mesh.RayCrossing;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * A closed sliding trajectory over any mesh, for benchmarks and plots: rays from the mesh's
 * centre in a tilted plane find the outermost surface, and each sample puts the cursor's centre
 * on that surface's normal so that the cursor is pushed in by a given depth. One sample per tick.
 */
public final class SlidePath {
    private SlidePath() {}

    /**
     * @param samples points on the lap
     * @param depth how far the cursor is pushed into the surface, m
     * @return device positions, flat x, y, z per sample (rays that miss an open mesh are left out)
     */
    public static double[] lap(TriangleMesh mesh, ViewTransform view, double cursorRadius, double depth, int samples) {
        double[] b = mesh.bounds();
        double cx = (b[0] + b[3]) / 2, cy = (b[1] + b[4]) / 2, cz = (b[2] + b[5]) / 2;
        // The plane's axes, tilted so that the path crosses triangles in every direction.
        double[] u = normalize(new double[] {1, 0.2, -0.3});
        double[] w = normalize(cross(u, normalize(new double[] {0.3, 1, 0.2})));
        double[] v = cross(w, u);
        double[] out = new double[3 * samples];
        double[] hit = new double[6], device = new double[3];
        int n = 0;
        double offset = (cursorRadius - depth) / view.scale();
        for (int i = 0; i < samples; i++) {
            double a = 2 * Math.PI * i / samples;
            double[] d = {Math.cos(a) * u[0] + Math.sin(a) * v[0], Math.cos(a) * u[1] + Math.sin(a) * v[1],
                Math.cos(a) * u[2] + Math.sin(a) * v[2]};
            if (outermostHit(mesh, cx, cy, cz, d, hit)) {
                view.toDevice(hit[0] + offset * hit[3], hit[1] + offset * hit[4], hit[2] + offset * hit[5], device);
                System.arraycopy(device, 0, out, 3 * n++, 3);
            }
        }
        return Arrays.copyOf(out, 3 * n);
    }

    /**
     * The farthest crossing of the ray from (ox, oy, oz) along {@code d} with the mesh
     * (Moeller-Trumbore), by brute force: its point and the crossed face's normal turned to face
     * along the ray, into {@code hit}. False when the ray leaves through a hole.
     */
    static boolean outermostHit(TriangleMesh mesh, double ox, double oy, double oz, double[] d, double[] hit) {
        double best = -1;
        int bestFace = -1;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            double dist = RayCrossing.along(mesh, t, ox, oy, oz, d);
            if (dist > best) {
                best = dist;
                bestFace = t;
            }
        }
        if (bestFace < 0) {
            return false;
        }
        double[] normal = new double[3];
        mesh.faceNormal(bestFace, normal);
        double facing = normal[0] * d[0] + normal[1] * d[1] + normal[2] * d[2] < 0 ? -1 : 1;
        hit[0] = ox + best * d[0];
        hit[1] = oy + best * d[1];
        hit[2] = oz + best * d[2];
        hit[3] = facing * normal[0];
        hit[4] = facing * normal[1];
        hit[5] = facing * normal[2];
        return true;
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double[] normalize(double[] a) {
        double len = Vec3.length(a[0], a[1], a[2]);
        return new double[] {a[0] / len, a[1] / len, a[2] / len};
    }
}
