package org.teddyx.geometry.joining;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.teddyx.mesh.TriangleMesh;

/**
 * The surface where a sampled field changes sign, as triangles: each grid cube is split into six
 * tetrahedra around its main diagonal (the Kuhn subdivision, which matches across neighbouring
 * cubes), and the field, linear in each tetrahedron, crosses it in one triangle or one
 * quadrilateral whose corners lie on its edges (Doi and Koide 1991). A corner is shared by every
 * piece that meets its edge, and the pieces of neighbouring tetrahedra meet along their common
 * face, so the surface is closed and manifold with no case table to get wrong: unlike marching
 * cubes there are no ambiguous cases. Each piece is turned to face where the field is positive
 * by an orientation sign computed on the cube's integer corners, exact.
 *
 * <p>A point is inside when its value is negative. Corners sit at least {@link #MARGIN} of an edge
 * from its ends, which moves the surface by under that share of a grid step but keeps every
 * piece's triangles of positive area (a value of zero would put several corners on one point).
 */
final class MarchingTetrahedra {
    /** The nearest a corner comes to an end of its edge, as a share of the edge. */
    static final double MARGIN = 0.02;

    /** The six tetrahedra of a cube, by corner (bit 0: +x, bit 1: +y, bit 2: +z), all along 0-7. */
    private static final int[][] TETRAHEDRA = {
        {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
    };

    private final SampleGrid grid;
    private final double[] field;
    private final Map<Long, Integer> corners = new HashMap<>();
    private double[] positions = new double[3 * 1024];
    private int vertices;
    private int[] triangles = new int[3 * 2048];
    private int count;

    private MarchingTetrahedra(SampleGrid grid, double[] field) {
        this.grid = grid;
        this.field = field;
    }

    /** The zero surface of {@code field} sampled on {@code grid}, facing the positive side. */
    static TriangleMesh extract(SampleGrid grid, double[] field) {
        MarchingTetrahedra m = new MarchingTetrahedra(grid, field);
        m.run();
        return new TriangleMesh(Arrays.copyOf(m.positions, 3 * m.vertices), Arrays.copyOf(m.triangles, 3 * m.count));
    }

    private void run() {
        int[] at = new int[8];
        for (int k = 0; k + 1 < grid.nz(); k++) {
            for (int j = 0; j + 1 < grid.ny(); j++) {
                for (int i = 0; i + 1 < grid.nx(); i++) {
                    int inside = 0;
                    for (int c = 0; c < 8; c++) {
                        at[c] = grid.index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
                        inside += field[at[c]] < 0 ? 1 : 0;
                    }
                    if (inside == 0 || inside == 8) {
                        continue;
                    }
                    for (int[] tet : TETRAHEDRA) {
                        tetrahedron(tet, at);
                    }
                }
            }
        }
    }

    private void tetrahedron(int[] tet, int[] at) {
        int mask = 0, inside = 0;
        for (int c = 0; c < 4; c++) {
            if (field[at[tet[c]]] < 0) {
                mask |= 1 << c;
                inside++;
            }
        }
        if (inside == 0 || inside == 4) {
            return;
        }
        if (inside == 1 || inside == 3) {
            // One corner alone on its side: a triangle across its three edges.
            boolean aloneInside = inside == 1;
            int s = 0;
            while (((mask >> s & 1) == 1) != aloneInside) {
                s++;
            }
            int o1 = (s + 1) % 4, o2 = (s + 2) % 4, o3 = (s + 3) % 4;
            int q1 = corner(at[tet[s]], at[tet[o1]]), q2 = corner(at[tet[s]], at[tet[o2]]), q3 = corner(at[tet[s]], at[tet[o3]]);
            // The triangle's normal points at the lone corner exactly when (o1, o2, o3, s) is positive.
            boolean towardsAlone = orient(tet[o1], tet[o2], tet[o3], tet[s]) > 0;
            if (towardsAlone == aloneInside) {
                emit(q1, q3, q2);
            } else {
                emit(q1, q2, q3);
            }
            return;
        }
        // Two inside (a, b), two outside (c, d): the quadrilateral a-c, a-d, b-d, b-c.
        int a = -1, b = -1, c = -1, d = -1;
        for (int v = 0; v < 4; v++) {
            if ((mask >> v & 1) == 1) {
                if (a < 0) {
                    a = v;
                } else {
                    b = v;
                }
            } else if (c < 0) {
                c = v;
            } else {
                d = v;
            }
        }
        int[] q = {corner(at[tet[a]], at[tet[c]]), corner(at[tet[a]], at[tet[d]]), corner(at[tet[b]], at[tet[d]]), corner(at[tet[b]], at[tet[c]])};
        if (quadTurn(tet[a], tet[b], tet[c], tet[d]) < 0) {
            int t = q[1];
            q[1] = q[3];
            q[3] = t;
        }
        if (distance2(q[0], q[2]) <= distance2(q[1], q[3])) {
            emit(q[0], q[1], q[2]);
            emit(q[0], q[2], q[3]);
        } else {
            emit(q[1], q[2], q[3]);
            emit(q[1], q[3], q[0]);
        }
    }

    /**
     * The sign of the quadrilateral's normal along inside-to-outside, from the cube's corners: its
     * normal is (M_bd - M_ac) x (M_bc - M_ad) for the edges' midpoints M, and the field's pieces
     * with any other corners along the same edges face the same way (the piece is planar and
     * never degenerates as its corners slide along their edges).
     */
    private static int quadTurn(int a, int b, int c, int d) {
        int[] u = new int[3], v = new int[3], w = new int[3];
        for (int k = 0; k < 3; k++) {
            int pa = a >> k & 1, pb = b >> k & 1, pc = c >> k & 1, pd = d >> k & 1;
            u[k] = pb + pd - pa - pc;
            v[k] = pb + pc - pa - pd;
            w[k] = pc + pd - pa - pb;
        }
        int nx = u[1] * v[2] - u[2] * v[1], ny = u[2] * v[0] - u[0] * v[2], nz = u[0] * v[1] - u[1] * v[0];
        return Integer.signum(nx * w[0] + ny * w[1] + nz * w[2]);
    }

    /** The orientation of cube corners (a, b, c, d): the sign of (b - a) x (c - a) . (d - a). */
    private static int orient(int a, int b, int c, int d) {
        int[] u = new int[3], v = new int[3], w = new int[3];
        for (int k = 0; k < 3; k++) {
            int pa = a >> k & 1;
            u[k] = (b >> k & 1) - pa;
            v[k] = (c >> k & 1) - pa;
            w[k] = (d >> k & 1) - pa;
        }
        int nx = u[1] * v[2] - u[2] * v[1], ny = u[2] * v[0] - u[0] * v[2], nz = u[0] * v[1] - u[1] * v[0];
        return Integer.signum(nx * w[0] + ny * w[1] + nz * w[2]);
    }

    /** The surface's corner on the edge between grid points g (inside) and o (outside), made once. */
    private int corner(int g, int o) {
        long key = g < o ? (long) g * grid.points() + o : (long) o * grid.points() + g;
        Integer known = corners.get(key);
        if (known != null) {
            return known;
        }
        double fg = field[g], fo = field[o];
        double t = Math.max(MARGIN, Math.min(1 - MARGIN, fg / (fg - fo)));
        if (3 * vertices + 3 > positions.length) {
            positions = Arrays.copyOf(positions, 2 * positions.length);
        }
        int nx = grid.nx(), ny = grid.ny();
        int gi = g % nx, gj = g / nx % ny, gk = g / (nx * ny);
        int oi = o % nx, oj = o / nx % ny, ok = o / (nx * ny);
        positions[3 * vertices] = grid.x(gi) + t * (grid.x(oi) - grid.x(gi));
        positions[3 * vertices + 1] = grid.y(gj) + t * (grid.y(oj) - grid.y(gj));
        positions[3 * vertices + 2] = grid.z(gk) + t * (grid.z(ok) - grid.z(gk));
        corners.put(key, vertices);
        return vertices++;
    }

    private double distance2(int a, int b) {
        double dx = positions[3 * a] - positions[3 * b], dy = positions[3 * a + 1] - positions[3 * b + 1], dz = positions[3 * a + 2] - positions[3 * b + 2];
        return dx * dx + dy * dy + dz * dz;
    }

    private void emit(int a, int b, int c) {
        if (3 * count + 3 > triangles.length) {
            triangles = Arrays.copyOf(triangles, 2 * triangles.length);
        }
        triangles[3 * count] = a;
        triangles[3 * count + 1] = b;
        triangles[3 * count + 2] = c;
        count++;
    }
}
