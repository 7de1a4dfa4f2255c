package org.teddyx.geometry.joining;

import java.util.Arrays;
import org.teddyx.geometry.remesh.TrianglePoints;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * The signed distance of a closed mesh, negative inside, sampled on a grid within a narrow band:
 * the distance to the nearest triangle where it is under the band's half-width, and the
 * half-width with the right sign beyond. As in Bridson's level-set construction (SDFGen, after
 * Tsai's closest point sweeping), each triangle scatters its exact distance to the grid points
 * within {@link #SHELL} steps of it, and sweeps in the eight diagonal directions then hand each
 * point's nearest triangle on to its neighbours, which keep it when it is nearer than their own:
 * the work is the band's, not every triangle's box of the band's width. The sign comes from the
 * parity of the mesh's crossings along each grid column ({@link ColumnCrossings}), which needs no
 * normals and is exact for any closed mesh.
 */
final class SignedDistanceGrid {
    /** How many grid steps from a triangle its distance is computed exactly. */
    static final double SHELL = 1.5;

    private SignedDistanceGrid() {}

    /** The signed distances of {@code mesh} at {@code grid}'s points, clamped to +-{@code band}. */
    static double[] of(TriangleMesh mesh, SampleGrid grid, double band) {
        double[] d = new double[grid.points()];
        Arrays.fill(d, band * band);
        int[] nearest = new int[grid.points()];
        Arrays.fill(nearest, -1);
        double shell = Math.min(band, SHELL * grid.h());
        double[] p = mesh.positions();
        int[] f = mesh.triangles();
        double[] x = new double[3], near = new double[3], scratch = new double[3];
        double h = grid.h();
        int[] lo = new int[3], hi = new int[3];
        double[] origin = {grid.x0(), grid.y0(), grid.z0()};
        int[] n = {grid.nx(), grid.ny(), grid.nz()};
        double[] normal = new double[3];
        for (int t = 0; t < f.length / 3; t++) {
            int a = 3 * f[3 * t], b = 3 * f[3 * t + 1], c = 3 * f[3 * t + 2];
            for (int k = 0; k < 3; k++) {
                double min = Math.min(p[a + k], Math.min(p[b + k], p[c + k])), max = Math.max(p[a + k], Math.max(p[b + k], p[c + k]));
                lo[k] = SampleGrid.ceil(min - shell, origin[k], h, n[k]);
                hi[k] = SampleGrid.floor(max + shell, origin[k], h, n[k]);
            }
            // Two cheap lower bounds on the distance to the triangle skip most of its box: the
            // distance to its plane, and to the sphere about its centroid through its farthest corner.
            Vec3.triangleCross(p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], p[c], p[c + 1], p[c + 2], normal);
            double len = Vec3.length(normal);
            double nx = len > 0 ? normal[0] / len : 0, ny = len > 0 ? normal[1] / len : 0, nz = len > 0 ? normal[2] / len : 0;
            double cx = (p[a] + p[b] + p[c]) / 3, cy = (p[a + 1] + p[b + 1] + p[c + 1]) / 3, cz = (p[a + 2] + p[b + 2] + p[c + 2]) / 3;
            double radius = Math.sqrt(Math.max(distance2(p, a, cx, cy, cz), Math.max(distance2(p, b, cx, cy, cz), distance2(p, c, cx, cy, cz))));
            for (int kz = lo[2]; kz <= hi[2]; kz++) {
                x[2] = grid.z(kz);
                for (int jy = lo[1]; jy <= hi[1]; jy++) {
                    x[1] = grid.y(jy);
                    int row = grid.index(0, jy, kz);
                    for (int ix = lo[0]; ix <= hi[0]; ix++) {
                        x[0] = grid.x(ix);
                        double best = d[row + ix];
                        double plane = nx * (x[0] - cx) + ny * (x[1] - cy) + nz * (x[2] - cz);
                        if (plane * plane >= best) {
                            continue;
                        }
                        double sphere = Math.sqrt(distance2(x, cx, cy, cz)) - radius;
                        if (sphere > 0 && sphere * sphere >= best) {
                            continue;
                        }
                        TrianglePoints.closest(p, a, b, c, x, near, scratch);
                        double d2 = distance2(near, x[0], x[1], x[2]);
                        if (d2 < best) {
                            d[row + ix] = d2;
                            nearest[row + ix] = t;
                        }
                    }
                }
            }
        }
        for (int round = 0; round < 1; round++) {
            for (int sweep = 0; sweep < 8; sweep++) {
                sweep(mesh, grid, d, nearest, band, shell, (sweep & 1) == 0 ? 1 : -1, (sweep & 2) == 0 ? 1 : -1, (sweep & 4) == 0 ? 1 : -1);
            }
        }
        ColumnCrossings crossings = ColumnCrossings.of(mesh);
        for (int j = 0; j < grid.ny(); j++) {
            for (int i = 0; i < grid.nx(); i++) {
                double[] zs = crossings.at(grid.x(i), grid.y(j));
                int below = 0;
                for (int k = 0; k < grid.nz(); k++) {
                    double z = grid.z(k);
                    while (below < zs.length && zs[below] <= z) {
                        below++;
                    }
                    int at = grid.index(i, j, k);
                    double distance = Math.sqrt(d[at]);
                    d[at] = below % 2 == 1 ? -distance : distance;
                }
            }
        }
        return d;
    }

    /**
     * One sweep in direction (di, dj, dk): each point tries the nearest triangles of its seven
     * neighbours behind it, those still within the band; a point nearer than the shell to a
     * triangle already has its exact distance.
     */
    private static void sweep(TriangleMesh mesh, SampleGrid grid, double[] d, int[] nearest, double band, double shell, int di, int dj, int dk) {
        double[] p = mesh.positions();
        int[] f = mesh.triangles();
        double[] x = new double[3], near = new double[3], scratch = new double[3];
        int nx = grid.nx(), ny = grid.ny(), nz = grid.nz();
        double limit = band * band, exact = shell * shell;
        for (int k = dk > 0 ? 1 : nz - 2; k >= 0 && k < nz; k += dk) {
            for (int j = dj > 0 ? 1 : ny - 2; j >= 0 && j < ny; j += dj) {
                for (int i = di > 0 ? 1 : nx - 2; i >= 0 && i < nx; i += di) {
                    int at = grid.index(i, j, k);
                    if (d[at] < exact) {
                        continue; // every triangle this near wrote its distance here: it is exact
                    }
                    for (int m = 1; m < 8; m++) {
                        int from = grid.index(i - ((m & 1) != 0 ? di : 0), j - ((m & 2) != 0 ? dj : 0), k - ((m & 4) != 0 ? dk : 0));
                        int t = nearest[from];
                        if (t < 0 || t == nearest[at] || d[from] >= limit) {
                            continue;
                        }
                        x[0] = grid.x(i);
                        x[1] = grid.y(j);
                        x[2] = grid.z(k);
                        TrianglePoints.closest(p, 3 * f[3 * t], 3 * f[3 * t + 1], 3 * f[3 * t + 2], x, near, scratch);
                        double d2 = distance2(near, x[0], x[1], x[2]);
                        if (d2 < d[at]) {
                            d[at] = d2;
                            nearest[at] = t;
                        }
                    }
                }
            }
        }
    }

    private static double distance2(double[] q, double x, double y, double z) {
        return distance2(q, 0, x, y, z);
    }

    private static double distance2(double[] q, int at, double x, double y, double z) {
        double dx = q[at] - x, dy = q[at + 1] - y, dz = q[at + 2] - z;
        return dx * dx + dy * dy + dz * dz;
    }
}
