package org.teddyx.geometry.poisson;

import java.util.Arrays;
import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;

/**
 * Solves -Lap f = {@code source} on a triangulated domain with f = 0 on its boundary, by linear
 * finite elements: the cotangent stiffness matrix (symmetric positive definite on the inner
 * points, whatever the triangles' angles) against the lumped load (a third of each triangle's
 * area to each corner), solved by conjugate gradients with a diagonal preconditioner to a
 * relative residual of {@link #TOLERANCE}. Deterministic: the same domain gives the same bits.
 */
public final class PoissonSolver {
    /** The relative residual the iteration stops at: far below what a figure's height shows. */
    static final double TOLERANCE = 1e-10;

    private PoissonSolver() {}

    /**
     * f at every point of the triangulation (0 at the first {@code boundary} points).
     *
     * @throws IllegalStateException if the iteration does not converge (it always does on a valid domain)
     */
    public static double[] solve(Triangulation domain, int boundary, double source) {
        List<Point2> pts = domain.points();
        int n = pts.size(), unknowns = n - boundary;
        double[] f = new double[n];
        if (unknowns <= 0) {
            return f;
        }
        Sparse k = Sparse.stiffness(domain, boundary);
        double[] b = new double[unknowns];
        for (Triangle t : domain.triangles()) {
            double share = source * area(pts.get(t.a()), pts.get(t.b()), pts.get(t.c())) / 3;
            for (int i = 0; i < 3; i++) {
                int v = t.corner(i);
                if (v >= boundary) {
                    b[v - boundary] += share;
                }
            }
        }
        double[] u = conjugateGradients(k, b);
        System.arraycopy(u, 0, f, boundary, unknowns);
        return f;
    }

    private static double[] conjugateGradients(Sparse a, double[] b) {
        int n = b.length;
        double[] x = new double[n], r = b.clone(), z = new double[n], p = new double[n], q = new double[n];
        double[] inverseDiagonal = new double[n];
        for (int i = 0; i < n; i++) {
            inverseDiagonal[i] = 1 / a.diagonal[i];
            z[i] = r[i] * inverseDiagonal[i];
        }
        System.arraycopy(z, 0, p, 0, n);
        double rz = dot(r, z), stop = TOLERANCE * Math.sqrt(dot(b, b));
        int limit = 20 * n + 100;
        for (int it = 0; it < limit; it++) {
            if (Math.sqrt(dot(r, r)) <= stop) {
                return x;
            }
            a.multiply(p, q);
            double alpha = rz / dot(p, q);
            for (int i = 0; i < n; i++) {
                x[i] += alpha * p[i];
                r[i] -= alpha * q[i];
                z[i] = r[i] * inverseDiagonal[i];
            }
            double next = dot(r, z);
            double beta = next / rz;
            rz = next;
            for (int i = 0; i < n; i++) {
                p[i] = z[i] + beta * p[i];
            }
        }
        throw new IllegalStateException("the Poisson solve did not converge in " + limit + " iterations");
    }

    private static double dot(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            s += a[i] * b[i];
        }
        return s;
    }

    static double area(Point2 a, Point2 b, Point2 c) {
        return Math.abs((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x())) / 2;
    }

    /** The stiffness matrix on the inner points, rows in compressed form, the diagonal apart. */
    private static final class Sparse {
        final double[] diagonal;
        final int[] start, column;
        final double[] value;

        private Sparse(double[] diagonal, int[] start, int[] column, double[] value) {
            this.diagonal = diagonal;
            this.start = start;
            this.column = column;
            this.value = value;
        }

        static Sparse stiffness(Triangulation domain, int boundary) {
            List<Point2> pts = domain.points();
            int n = pts.size() - boundary;
            double[] diagonal = new double[n];
            // Each triangle gives each of its three edges half the cotangent of the angle opposite.
            int triangles = domain.triangles().size();
            long[] keys = new long[3 * triangles];
            double[] weights = new double[3 * triangles];
            int count = 0;
            for (Triangle t : domain.triangles()) {
                for (int i = 0; i < 3; i++) {
                    int p = t.corner(i), q = t.corner((i + 1) % 3), o = t.corner((i + 2) % 3);
                    double w = cotangent(pts.get(o), pts.get(p), pts.get(q)) / 2;
                    if (p >= boundary) {
                        diagonal[p - boundary] += w;
                    }
                    if (q >= boundary) {
                        diagonal[q - boundary] += w;
                    }
                    if (p >= boundary && q >= boundary) {
                        int a = Math.min(p, q) - boundary, b = Math.max(p, q) - boundary;
                        keys[count] = ((long) a << 32) | b;
                        weights[count++] = -w;
                    }
                }
            }
            // Sum the two triangles' shares of each inner edge, then lay the rows out both ways.
            Integer[] order = new Integer[count];
            for (int i = 0; i < count; i++) {
                order[i] = i;
            }
            long[] k = keys;
            Arrays.sort(order, (x, y) -> Long.compare(k[x], k[y]));
            long[] edgeKeys = new long[count];
            double[] edgeWeights = new double[count];
            int edges = 0;
            for (int i = 0; i < count; i++) {
                long key = keys[order[i]];
                if (edges > 0 && edgeKeys[edges - 1] == key) {
                    edgeWeights[edges - 1] += weights[order[i]];
                } else {
                    edgeKeys[edges] = key;
                    edgeWeights[edges++] = weights[order[i]];
                }
            }
            int[] start = new int[n + 1];
            for (int e = 0; e < edges; e++) {
                start[(int) (edgeKeys[e] >>> 32) + 1]++;
                start[(int) edgeKeys[e] + 1]++;
            }
            for (int i = 0; i < n; i++) {
                start[i + 1] += start[i];
            }
            int[] fill = Arrays.copyOf(start, n);
            int[] column = new int[2 * edges];
            double[] value = new double[2 * edges];
            for (int e = 0; e < edges; e++) {
                int a = (int) (edgeKeys[e] >>> 32), b = (int) edgeKeys[e];
                column[fill[a]] = b;
                value[fill[a]++] = edgeWeights[e];
                column[fill[b]] = a;
                value[fill[b]++] = edgeWeights[e];
            }
            return new Sparse(diagonal, start, column, value);
        }

        void multiply(double[] x, double[] out) {
            for (int i = 0; i < diagonal.length; i++) {
                double s = diagonal[i] * x[i];
                for (int j = start[i]; j < start[i + 1]; j++) {
                    s += value[j] * x[column[j]];
                }
                out[i] = s;
            }
        }

        /** The cotangent of the angle at o in the triangle o, p, q. */
        private static double cotangent(Point2 o, Point2 p, Point2 q) {
            double ux = p.x() - o.x(), uy = p.y() - o.y(), vx = q.x() - o.x(), vy = q.y() - o.y();
            return (ux * vx + uy * vy) / Math.abs(ux * vy - uy * vx);
        }
    }
}
