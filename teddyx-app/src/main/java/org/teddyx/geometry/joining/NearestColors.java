package org.teddyx.geometry.joining;

import java.util.Arrays;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexColors;

/**
 * The colours of a joined figure: each vertex takes the colour of the nearest vertex of either
 * part (a part with no colours counts as clay), found over a uniform grid of the parts' vertices.
 */
final class NearestColors {
    private final double[] p;
    private final int[] color;
    private final double x0, y0, z0, cell;
    private final int nx, ny, nz;
    private final int[] start, items;

    private NearestColors(TriangleMesh a, TriangleMesh b) {
        int na = a.vertexCount(), n = na + b.vertexCount();
        p = Arrays.copyOf(a.positions(), 3 * n);
        System.arraycopy(b.positions(), 0, p, 3 * na, 3 * b.vertexCount());
        color = new int[n];
        for (int v = 0; v < n; v++) {
            TriangleMesh m = v < na ? a : b;
            int w = v < na ? v : v - na;
            color[v] = m.hasColors() ? m.color(w) : VertexColors.CLAY;
        }
        double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int v = 0; v < n; v++) {
            for (int k = 0; k < 3; k++) {
                lo[k] = Math.min(lo[k], p[3 * v + k]);
                hi[k] = Math.max(hi[k], p[3 * v + k]);
            }
        }
        double volume = Math.max((hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]), Double.MIN_NORMAL);
        double side = Math.max(Math.cbrt(4 * volume / n), 1e-9 * Math.max(hi[0] - lo[0], Math.max(hi[1] - lo[1], hi[2] - lo[2])));
        x0 = lo[0];
        y0 = lo[1];
        z0 = lo[2];
        cell = side;
        nx = Math.min(512, (int) ((hi[0] - lo[0]) / side) + 1);
        ny = Math.min(512, (int) ((hi[1] - lo[1]) / side) + 1);
        nz = Math.min(512, (int) ((hi[2] - lo[2]) / side) + 1);
        start = new int[nx * ny * nz + 1];
        for (int v = 0; v < n; v++) {
            start[cellOf(v) + 1]++;
        }
        for (int c = 0; c < nx * ny * nz; c++) {
            start[c + 1] += start[c];
        }
        items = new int[n];
        int[] fill = Arrays.copyOf(start, nx * ny * nz);
        for (int v = 0; v < n; v++) {
            items[fill[cellOf(v)]++] = v;
        }
    }

    /** {@code mesh} with each vertex in the colour of the nearest vertex of {@code a} or {@code b}. */
    static TriangleMesh paint(TriangleMesh mesh, TriangleMesh a, TriangleMesh b) {
        NearestColors nearest = new NearestColors(a, b);
        int[] out = new int[mesh.vertexCount()];
        for (int v = 0; v < out.length; v++) {
            out[v] = nearest.colorAt(mesh.x(v), mesh.y(v), mesh.z(v));
        }
        return mesh.withColors(out);
    }

    private int cellOf(int v) {
        return (index(p[3 * v + 2], z0, nz) * ny + index(p[3 * v + 1], y0, ny)) * nx + index(p[3 * v], x0, nx);
    }

    private int index(double u, double origin, int n) {
        return Math.max(0, Math.min(n - 1, (int) Math.floor((u - origin) / cell)));
    }

    /** The colour of the vertex nearest (x, y, z): rings of cells outwards until none can hold a nearer one. */
    private int colorAt(double x, double y, double z) {
        int ci = index(x, x0, nx), cj = index(y, y0, ny), ck = index(z, z0, nz);
        double best = Double.POSITIVE_INFINITY;
        int found = -1;
        for (int ring = 0; ring <= Math.max(nx, Math.max(ny, nz)); ring++) {
            // Every vertex in a cell beyond this ring is farther than ring cells from the query.
            if (found >= 0 && (ring - 1) * cell > Math.sqrt(best)) {
                break;
            }
            for (int k = ck - ring; k <= ck + ring; k++) {
                for (int j = cj - ring; j <= cj + ring; j++) {
                    for (int i = ci - ring; i <= ci + ring; i++) {
                        boolean shell = Math.abs(i - ci) == ring || Math.abs(j - cj) == ring || Math.abs(k - ck) == ring;
                        if (!shell || i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) {
                            continue;
                        }
                        int c = (k * ny + j) * nx + i;
                        for (int s = start[c]; s < start[c + 1]; s++) {
                            int v = items[s];
                            double dx = p[3 * v] - x, dy = p[3 * v + 1] - y, dz = p[3 * v + 2] - z;
                            double d2 = dx * dx + dy * dy + dz * dz;
                            if (d2 < best) {
                                best = d2;
                                found = v;
                            }
                        }
                    }
                }
            }
        }
        return color[found];
    }
}
