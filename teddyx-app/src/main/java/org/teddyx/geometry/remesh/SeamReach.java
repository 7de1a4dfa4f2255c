package org.teddyx.geometry.remesh;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.PriorityQueue;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;
import org.teddyx.mesh.VertexRings;

/**
 * How far from a seam its rounded blend reaches, graded by the crease: a seam vertex where the
 * two sides meet at a normal turn of theta needs a fillet whose tangent points lie r tan(theta/2)
 * from it, r the fillet's radius (a rolling ball's blend), so that every edge across the fillet
 * turns by about the same few degrees. A crease of 90 degrees reaches r, one of 150 (a stroke
 * grazing the surface) 3.7 r. Each vertex's share of the reach is the least, over the seam
 * vertices, of its distance from them over their reach: the band is a union of discs round the
 * seam, wide where the crease is sharp and tapering to the narrow one elsewhere.
 */
final class SeamReach {
    /** Each seam vertex's reach; NaN for the others. */
    private final double[] reach;
    private final double[] seam;
    private final double[] seamReach;

    private SeamReach(TriangleMesh figure, boolean[] isSeam, double[] reach) {
        this.reach = reach;
        int count = 0;
        for (boolean b : isSeam) {
            count += b ? 1 : 0;
        }
        seam = new double[3 * count];
        seamReach = new double[count];
        for (int v = 0, k = 0; v < isSeam.length; v++) {
            if (isSeam[v]) {
                seam[3 * k] = figure.x(v);
                seam[3 * k + 1] = figure.y(v);
                seam[3 * k + 2] = figure.z(v);
                seamReach[k++] = reach[v];
            }
        }
    }

    /**
     * The reaches of {@code figure}'s seam: each seam vertex's crease, the largest normal turn
     * across an edge to another seam vertex, sets its reach at {@code narrow} for a crease of
     * 90 degrees or less and at {@code narrow} tan(theta / 2) above, at most {@code widest}.
     */
    static SeamReach of(TriangleMesh figure, boolean[] isSeam, double narrow, double widest) {
        double[] crease = creases(figure, isSeam);
        double[] reach = new double[figure.vertexCount()];
        Arrays.fill(reach, Double.NaN);
        for (int v = 0; v < reach.length; v++) {
            if (isSeam[v]) {
                double turn = Math.toRadians(Math.min(crease[v], 179));
                reach[v] = Math.min(widest, narrow * Math.max(1, Math.tan(turn / 2)));
            }
        }
        return new SeamReach(figure, isSeam, reach);
    }

    /** The reach of seam vertex v. */
    double reach(int v) {
        return reach[v];
    }

    /** The least distance of a point from a seam vertex over that vertex's reach: under 1 within the band. */
    double share(double x, double y, double z) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < seamReach.length; i++) {
            double dx = seam[3 * i] - x, dy = seam[3 * i + 1] - y, dz = seam[3 * i + 2] - z;
            best = Math.min(best, (dx * dx + dy * dy + dz * dz) / (seamReach[i] * seamReach[i]));
        }
        return Math.sqrt(best);
    }

    /**
     * Each vertex's share of the reach along the surface: its distance over the figure's edges
     * from a seam vertex over that vertex's reach, the least found by a Dijkstra search that
     * carries the reach of the seam vertex each path starts from; infinite beyond {@code limit}.
     * Along the surface, not through space, so that the other side of a thin part is not reached.
     */
    double[] shares(TriangleMesh figure, boolean[] isSeam, double limit) {
        int n = figure.vertexCount();
        int[][] rings = VertexRings.of(figure.triangles(), n);
        double[] share = new double[n];
        Arrays.fill(share, Double.POSITIVE_INFINITY);
        PriorityQueue<double[]> queue = new PriorityQueue<>((a, b) -> Double.compare(a[0], b[0]));
        for (int v = 0; v < n; v++) {
            if (isSeam[v]) {
                share[v] = 0;
                queue.add(new double[] {0, v, reach[v]});
            }
        }
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int v = (int) top[1];
            if (top[0] > share[v] || top[0] > limit) {
                continue;
            }
            for (int w : rings[v]) {
                double next = top[0] + Math.sqrt(sq(figure.x(v) - figure.x(w)) + sq(figure.y(v) - figure.y(w))
                        + sq(figure.z(v) - figure.z(w))) / top[2];
                if (next < share[w]) {
                    share[w] = next;
                    queue.add(new double[] {next, w, top[2]});
                }
            }
        }
        return share;
    }

    /** Each seam vertex's crease: the largest angle between the normals of the faces on its edges to other seam vertices, degrees. */
    static double[] creases(TriangleMesh m, boolean[] isSeam) {
        int n = m.vertexCount();
        double[] crease = new double[n];
        Map<Long, Integer> open = new HashMap<>();
        double[] a = new double[3], b = new double[3], c = new double[3];
        for (int t = 0; t < m.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                int u = m.corner(t, k), w = m.corner(t, (k + 1) % 3);
                if (!isSeam[u] || !isSeam[w]) {
                    continue;
                }
                long key = Math.min(u, w) * (long) n + Math.max(u, w);
                Integer other = open.remove(key);
                if (other == null) {
                    open.put(key, t);
                    continue;
                }
                normal(m, t, a);
                normal(m, other, b);
                Vec3.cross(a, b, c);
                double turn = Math.toDegrees(Math.atan2(Vec3.length(c), Vec3.dot(a, b)));
                crease[u] = Math.max(crease[u], turn);
                crease[w] = Math.max(crease[w], turn);
            }
        }
        return crease;
    }

    private static void normal(TriangleMesh m, int t, double[] out) {
        int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
        Vec3.triangleCross(m.x(a), m.y(a), m.z(a), m.x(b), m.y(b), m.z(b), m.x(c), m.y(c), m.z(c), out);
    }

    private static double sq(double v) {
        return v * v;
    }
}
