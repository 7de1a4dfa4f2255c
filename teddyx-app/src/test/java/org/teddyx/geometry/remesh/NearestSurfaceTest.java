package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.TestFigures;

/** The grid search against the brute force over every triangle, and against itself without a hint. */
class NearestSurfaceTest {
    @Test
    void theNearestPointFoundThroughTheGridIsTheNearestOfAllTriangles() {
        TriangleMesh mesh = TestFigures.ellipsoid(3, 2, 1, 0.5);
        NearestSurface surface = new NearestSurface(mesh, 0.1);
        Random random = new Random(5);
        for (int i = 0; i < 2000; i++) {
            // Points near the surface, as the remesher asks, and some far off it.
            double scale = i % 10 == 0 ? 3 : 1.1;
            double[] q = {scale * (2 * random.nextDouble() - 1) * 2, scale * (2 * random.nextDouble() - 1), scale * (2 * random.nextDouble() - 1) * 0.5};
            double[] found = q.clone();
            surface.project(found, 0);
            assertEquals(bruteForce(mesh, q), distance(found, q), 1e-12, "query " + i);
        }
    }

    @Test
    void aHintNeverChangesTheTriangleOrThePointFound() {
        TriangleMesh mesh = TestFigures.ellipsoid(3, 2, 1, 0.5);
        NearestSurface surface = new NearestSurface(mesh, 0.1);
        Random random = new Random(11);
        int triangles = mesh.triangleCount();
        for (int i = 0; i < 5000; i++) {
            double scale = i % 10 == 0 ? 3 : 1.1;
            double[] q = {scale * (2 * random.nextDouble() - 1) * 2, scale * (2 * random.nextDouble() - 1), scale * (2 * random.nextDouble() - 1) * 0.5};
            // Some queries on the surface itself (at a corner, where several triangles tie).
            if (i % 7 == 0) {
                int v = mesh.corner(random.nextInt(triangles), random.nextInt(3));
                q = new double[] {mesh.x(v), mesh.y(v), mesh.z(v)};
            }
            double[] plain = q.clone();
            int found = surface.project(plain, 0, -1);
            // The hint: the answer itself, a neighbour of it, or any triangle at all.
            int hint = i % 3 == 0 ? found : i % 3 == 1 ? Math.min(triangles - 1, found + 1) : random.nextInt(triangles);
            double[] hinted = q.clone();
            assertEquals(found, surface.project(hinted, 0, hint), "query " + i + " with hint " + hint);
            assertArrayEquals(plain, hinted, 0.0, "query " + i);
        }
    }

    @Test
    void theNearestPointIsTrianglePointsToTheLastBit() {
        TriangleMesh mesh = TestFigures.ellipsoid(3, 2, 1, 0.5);
        NearestSurface surface = new NearestSurface(mesh, 10);
        double[] p = mesh.positions();
        Random random = new Random(13);
        double[] expected = new double[3], scratch = new double[3];
        for (int i = 0; i < 5000; i++) {
            double[] q = {4 * random.nextDouble() - 2, 3 * random.nextDouble() - 1.5, 2 * random.nextDouble() - 1};
            int t = surface.project(q.clone(), 0, -1);
            TrianglePoints.closest(p, 3 * mesh.corner(t, 0), 3 * mesh.corner(t, 1), 3 * mesh.corner(t, 2), q, expected, scratch);
            double[] moved = q.clone();
            surface.project(moved, 0, -1);
            assertArrayEquals(expected, moved, 0.0, "query " + i);
        }
    }

    private static double bruteForce(TriangleMesh m, double[] q) {
        double best = Double.POSITIVE_INFINITY;
        double[] p = m.positions();
        double[] out = new double[3];
        // Every side, and the foot of the perpendicular when it falls inside (by edge sides, not barycentrics).
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = 3 * m.corner(t, 0), b = 3 * m.corner(t, 1), c = 3 * m.corner(t, 2);
            best = Math.min(best, Math.sqrt(Segments.closest(p, a, b, q, out)));
            best = Math.min(best, Math.sqrt(Segments.closest(p, b, c, q, out)));
            best = Math.min(best, Math.sqrt(Segments.closest(p, c, a, q, out)));
            double[] n = cross(p, a, b, c);
            double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            double h = ((q[0] - p[a]) * n[0] + (q[1] - p[a + 1]) * n[1] + (q[2] - p[a + 2]) * n[2]) / len;
            double[] f = {q[0] - h * n[0] / len, q[1] - h * n[1] / len, q[2] - h * n[2] / len};
            // f inside the triangle when it is on the inner side of all three edges.
            if (side(p, a, b, f, n) >= 0 && side(p, b, c, f, n) >= 0 && side(p, c, a, f, n) >= 0) {
                best = Math.min(best, Math.abs(h));
            }
        }
        return best;
    }

    private static double side(double[] p, int a, int b, double[] f, double[] n) {
        double ex = p[b] - p[a], ey = p[b + 1] - p[a + 1], ez = p[b + 2] - p[a + 2];
        double wx = f[0] - p[a], wy = f[1] - p[a + 1], wz = f[2] - p[a + 2];
        return (ey * wz - ez * wy) * n[0] + (ez * wx - ex * wz) * n[1] + (ex * wy - ey * wx) * n[2];
    }

    private static double[] cross(double[] p, int a, int b, int c) {
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        return new double[] {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    }

    private static double distance(double[] u, double[] w) {
        return Math.sqrt((u[0] - w[0]) * (u[0] - w[0]) + (u[1] - w[1]) * (u[1] - w[1]) + (u[2] - w[2]) * (u[2] - w[2]));
    }
}
