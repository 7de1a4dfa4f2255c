package org.teddyx.geometry.remesh;

import java.util.Arrays;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * The smoothest surface over a region with its surroundings held: the free vertices are placed
 * where the sum of the squared umbrella vectors (each vertex's offset from its neighbours' mean)
 * over them and their neighbours is least, the discrete thin-plate energy (Kobbelt, Campagna,
 * Vorsatz and Seidel 1998, "Interactive multi-resolution modeling on arbitrary meshes"; Botsch
 * and Kobbelt 2004, "An intuitive framework for real-time freeform modeling"). Counting the umbrellas
 * of the held vertices next to the region makes the blend meet them tangentially: the patch leaves
 * the held surface without a crease, and a crease inside it (a cut face meeting the figure) becomes
 * a rounded fillet. Solved exactly, by conjugate gradients on the least-squares problem (CGLS),
 * for each coordinate; it is linear in the positions, so it neither shrinks nor drifts over the
 * iterations as repeated smoothing steps do.
 */
final class ThinPlateFairing {
    /** Iterations at most; the relative residual below stops them sooner. */
    static final int MAX_ITERATIONS = 1500;
    /**
     * The relative size of the normal equations' residual at which the solve stops: on the cut's
     * random cases 1e-10, 1e-6 and 1e-4 give the same figures to the reports' precision, 1e-6 in 59 %
     * of 1e-10's iterations (about 175 a solve).
     */
    private static final double TOLERANCE = 1e-6;

    private final int[][] ring;
    /** The rows: the free vertices, then their held neighbours. */
    private final int[] rows;
    /** Each vertex slot's index among the free ones, or -1. */
    private final int[] free;
    private final int freeCount;

    private ThinPlateFairing(HalfEdgeMesh mesh, boolean[] isFree) {
        int slots = mesh.vertexSlots();
        ring = new int[slots][];
        free = new int[slots];
        Arrays.fill(free, -1);
        int n = 0;
        for (int v = 0; v < slots; v++) {
            if (!mesh.isVertexDeleted(v) && v < isFree.length && isFree[v]) {
                free[v] = n++;
            }
        }
        freeCount = n;
        boolean[] isRow = new boolean[slots];
        int[] rowList = new int[slots];
        int rowCount = 0;
        for (int v = 0; v < slots; v++) {
            if (free[v] >= 0) {
                isRow[v] = true;
                rowList[rowCount++] = v;
            }
        }
        for (int i = 0, end = rowCount; i < end; i++) {
            for (int w : ring(mesh, rowList[i])) {
                if (!isRow[w]) {
                    isRow[w] = true;
                    rowList[rowCount++] = w;
                }
            }
        }
        for (int i = 0; i < rowCount; i++) {
            ring(mesh, rowList[i]);
        }
        rows = Arrays.copyOf(rowList, rowCount);
    }

    private int[] ring(HalfEdgeMesh mesh, int v) {
        if (ring[v] == null) {
            int[] out = new int[mesh.valence(v)];
            int h0 = mesh.halfEdge(v), h = h0, k = 0;
            do {
                out[k++] = mesh.target(h);
                h = mesh.rotate(h);
            } while (h != h0);
            ring[v] = out;
        }
        return ring[v];
    }

    /**
     * Moves the vertices with {@code isFree[v]} of {@code mesh} to the thin-plate surface over
     * the others, each free vertex v also drawn towards {@code anchor[3v..]} with weight
     * {@code weight[v]} (its squared distance from it counted that many times beside the
     * umbrellas): a vertex of weight 0 goes wherever the blend takes it, a heavy one stays near
     * its anchor.
     */
    static void fair(HalfEdgeMesh mesh, boolean[] isFree, double[] anchor, double[] weight) {
        ThinPlateFairing t = new ThinPlateFairing(mesh, isFree);
        if (t.freeCount == 0) {
            return;
        }
        double[] p = mesh.copyPositions();
        double[] root = new double[t.freeCount];
        for (int v = 0; v < t.free.length; v++) {
            if (t.free[v] >= 0) {
                root[t.free[v]] = Math.sqrt(weight[v]);
            }
        }
        for (int k = 0; k < 3; k++) {
            t.solve(p, k, anchor, root);
        }
        mesh.setPositions(p);
    }

    /**
     * CGLS on coordinate k: minimise |A x - b|, x the free vertices' coordinate, A's rows the
     * umbrellas of the rows (b the held vertices' share, negated) and then each free vertex
     * times the root of its weight (b its anchor's coordinate times the same).
     */
    private void solve(double[] p, int k, double[] anchor, double[] root) {
        double[] x = new double[freeCount];
        int[] vertexOf = new int[freeCount];
        for (int v = 0; v < free.length; v++) {
            if (free[v] >= 0) {
                x[free[v]] = p[3 * v + k];
                vertexOf[free[v]] = v;
            }
        }
        // r = b - A x: the umbrellas as they are, negated, then the weighted offsets to the anchors.
        int m = rows.length;
        double[] r = new double[m + freeCount];
        for (int i = 0; i < m; i++) {
            r[i] = -umbrella(p, k, rows[i]);
        }
        for (int i = 0; i < freeCount; i++) {
            r[m + i] = root[i] * (anchor[3 * vertexOf[i] + k] - x[i]);
        }
        // Preconditioned by the normal equations' diagonal (Jacobi): the pull's weights range
        // from nothing at the seam to sixty at the band's edge, and the plain iteration took 4.4
        // times the base's iterations on the cut's random cases.
        double[] s = transposed(r, root);
        double[] z = scaled(s, root);
        double[] d = z.clone();
        double gamma = dot(s, z), start = gamma;
        double[] q = new double[m + freeCount];
        int its = 0;
        for (int it = 0; it < MAX_ITERATIONS && gamma > TOLERANCE * TOLERANCE * start && gamma > 0; it++) {
            its++;
            applied(d, q, root);
            double qq = dot(q, q);
            if (!(qq > 0)) {
                break;
            }
            double alpha = gamma / qq;
            for (int i = 0; i < freeCount; i++) {
                x[i] += alpha * d[i];
            }
            for (int i = 0; i < r.length; i++) {
                r[i] -= alpha * q[i];
            }
            s = transposed(r, root);
            z = scaled(s, root);
            double next = dot(s, z);
            double beta = next / gamma;
            gamma = next;
            for (int i = 0; i < freeCount; i++) {
                d[i] = z[i] + beta * d[i];
            }
        }
        for (int i = 0; i < freeCount; i++) {
            p[3 * vertexOf[i] + k] = x[i];
        }
    }

    /** s divided by the diagonal of A^T A. */
    private double[] scaled(double[] s, double[] root) {
        if (diagonal == null) {
            diagonal = new double[freeCount];
            for (int v : rows) {
                double c = 1.0 / ring[v].length;
                for (int w : ring[v]) {
                    if (free[w] >= 0) {
                        diagonal[free[w]] += c * c;
                    }
                }
                if (free[v] >= 0) {
                    // v's own coefficient is -1, less c for each time v appears in its own ring (never).
                    diagonal[free[v]] += 1;
                }
            }
            for (int i = 0; i < freeCount; i++) {
                diagonal[i] += root[i] * root[i];
            }
        }
        double[] out = new double[freeCount];
        for (int i = 0; i < freeCount; i++) {
            out[i] = s[i] / diagonal[i];
        }
        return out;
    }

    /** The diagonal of the normal equations, made on the first solve (the same for the three coordinates). */
    private double[] diagonal;

    private double umbrella(double[] p, int k, int v) {
        double sum = 0;
        for (int w : ring[v]) {
            sum += p[3 * w + k];
        }
        return sum / ring[v].length - p[3 * v + k];
    }

    /** q = A d: the umbrellas of a displacement d of the free vertices alone, then d weighted. */
    private void applied(double[] d, double[] q, double[] root) {
        for (int i = 0; i < rows.length; i++) {
            int v = rows[i];
            double sum = 0;
            for (int w : ring[v]) {
                if (free[w] >= 0) {
                    sum += d[free[w]];
                }
            }
            q[i] = sum / ring[v].length - (free[v] >= 0 ? d[free[v]] : 0);
        }
        for (int i = 0; i < freeCount; i++) {
            q[rows.length + i] = root[i] * d[i];
        }
    }

    /** A^T r. */
    private double[] transposed(double[] r, double[] root) {
        double[] out = new double[freeCount];
        for (int i = 0; i < freeCount; i++) {
            out[i] = root[i] * r[rows.length + i];
        }
        for (int i = 0; i < rows.length; i++) {
            int v = rows[i];
            double share = r[i] / ring[v].length;
            for (int w : ring[v]) {
                if (free[w] >= 0) {
                    out[free[w]] += share;
                }
            }
            if (free[v] >= 0) {
                out[free[v]] -= r[i];
            }
        }
        return out;
    }

    private static double dot(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            s += a[i] * b[i];
        }
        return s;
    }
}
