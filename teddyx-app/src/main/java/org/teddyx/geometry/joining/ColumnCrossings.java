package org.teddyx.geometry.joining;

import java.util.Arrays;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.mesh.TriangleMesh;

/**
 * Where vertical lines (parallel to z) cross a closed mesh: the depths at which a column enters
 * and leaves the solid. A triangle is crossed when the column's (x, y) lies inside its shadow on
 * the x-y plane, decided with exact orientation signs; a column through a shadow's edge or corner
 * counts as moved by an infinitesimal step (+x, then +y), so each point of the plane lies in the
 * shadows of exactly one of two triangles on either side of a shared edge (two or none across a
 * silhouette edge, where the surface only touches the line). The crossings of a closed mesh then
 * come in pairs, and a point is inside exactly when an odd number lie below it: the parity sign.
 */
final class ColumnCrossings {
    private final double[] p;
    private final int[] f;
    /** The 2D grid of triangle shadows: cell start offsets into {@code items}. */
    private final int[] start, items;
    private final double x0, y0, cell;
    private final int nx, ny;

    private ColumnCrossings(TriangleMesh mesh) {
        this.p = mesh.positions();
        this.f = mesh.triangles();
        double[] b = mesh.bounds();
        int faces = f.length / 3;
        double area = Math.max((b[3] - b[0]) * (b[4] - b[1]), Double.MIN_NORMAL);
        // About two triangle shadows per cell.
        this.cell = Math.max(Math.sqrt(2 * area / Math.max(1, faces)), 1e-9 * Math.max(b[3] - b[0], b[4] - b[1]));
        this.x0 = b[0];
        this.y0 = b[1];
        this.nx = Math.max(1, Math.min(2048, (int) ((b[3] - b[0]) / cell) + 1));
        this.ny = Math.max(1, Math.min(2048, (int) ((b[4] - b[1]) / cell) + 1));
        int[] count = new int[nx * ny + 1];
        for (int t = 0; t < faces; t++) {
            forCells(t, c -> count[c + 1]++);
        }
        for (int c = 0; c < nx * ny; c++) {
            count[c + 1] += count[c];
        }
        this.start = count.clone();
        this.items = new int[count[nx * ny]];
        int[] fill = Arrays.copyOf(count, nx * ny);
        for (int t = 0; t < faces; t++) {
            int face = t;
            forCells(t, c -> items[fill[c]++] = face);
        }
    }

    /** The crossings of {@code mesh}'s columns; the mesh is read, not copied. */
    static ColumnCrossings of(TriangleMesh mesh) {
        return new ColumnCrossings(mesh);
    }

    private interface CellAction {
        void at(int cell);
    }

    private void forCells(int t, CellAction action) {
        double lx = Double.POSITIVE_INFINITY, ly = Double.POSITIVE_INFINITY, hx = Double.NEGATIVE_INFINITY, hy = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < 3; k++) {
            int v = f[3 * t + k];
            lx = Math.min(lx, p[3 * v]);
            hx = Math.max(hx, p[3 * v]);
            ly = Math.min(ly, p[3 * v + 1]);
            hy = Math.max(hy, p[3 * v + 1]);
        }
        for (int j = cellY(ly); j <= cellY(hy); j++) {
            for (int i = cellX(lx); i <= cellX(hx); i++) {
                action.at(j * nx + i);
            }
        }
    }

    private int cellX(double x) {
        return Math.max(0, Math.min(nx - 1, (int) Math.floor((x - x0) / cell)));
    }

    private int cellY(double y) {
        return Math.max(0, Math.min(ny - 1, (int) Math.floor((y - y0) / cell)));
    }

    /**
     * The depths at which the column through (x, y) crosses the mesh, sorted upwards; an empty
     * array when it misses. For a closed mesh their number is even.
     */
    double[] at(double x, double y) {
        if (x < x0 - cell || y < y0 - cell || x > x0 + (nx + 1) * cell || y > y0 + (ny + 1) * cell) {
            return new double[0];
        }
        int c = cellY(y) * nx + cellX(x);
        double[] out = new double[8];
        int n = 0;
        for (int i = start[c]; i < start[c + 1]; i++) {
            int t = items[i];
            double z = crossing(t, x, y);
            if (!Double.isNaN(z)) {
                if (n == out.length) {
                    out = Arrays.copyOf(out, 2 * n);
                }
                out[n++] = z;
            }
        }
        out = Arrays.copyOf(out, n);
        Arrays.sort(out);
        return out;
    }

    /** The depth at which the column through (x, y) crosses triangle t, or NaN when it misses it. */
    private double crossing(int t, double x, double y) {
        int a = 3 * f[3 * t], b = 3 * f[3 * t + 1], c = 3 * f[3 * t + 2];
        int turn = Predicates.orient2d(p[a], p[a + 1], p[b], p[b + 1], p[c], p[c + 1]);
        if (turn == 0) {
            return Double.NaN; // a shadow of no area: the perturbed column misses it
        }
        if (!inside(a, b, x, y, turn) || !inside(b, c, x, y, turn) || !inside(c, a, x, y, turn)) {
            return Double.NaN;
        }
        // Barycentric interpolation of z over the shadow (its area is not zero).
        double ax = p[a], ay = p[a + 1];
        double ux = p[b] - ax, uy = p[b + 1] - ay, vx = p[c] - ax, vy = p[c + 1] - ay;
        double det = ux * vy - uy * vx, wx = x - ax, wy = y - ay;
        double s = (wx * vy - wy * vx) / det, r = (ux * wy - uy * wx) / det;
        return p[a + 2] + s * (p[b + 2] - p[a + 2]) + r * (p[c + 2] - p[a + 2]);
    }

    /**
     * Whether (x, y), moved by the infinitesimal step, lies on the inner side of edge u-w of a
     * shadow turning {@code turn}: strictly, or on the edge's line with the step pointing inward.
     */
    private boolean inside(int u, int w, double x, double y, int turn) {
        int side = Predicates.orient2d(p[u], p[u + 1], p[w], p[w + 1], x, y) * turn;
        if (side != 0) {
            return side > 0;
        }
        // On the line: the step (1, epsilon) points inward when cross(edge, step) has the shadow's turn.
        double ex = (p[w] - p[u]) * turn, ey = (p[w + 1] - p[u + 1]) * turn;
        return ey < 0 || ey == 0 && ex > 0;
    }
}
