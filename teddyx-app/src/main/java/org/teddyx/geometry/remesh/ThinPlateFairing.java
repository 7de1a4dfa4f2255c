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
        t.solve(p, anchor, root);
        mesh.setPositions(p);
    }

    /**
     * CGLS on each coordinate k: minimise |A x - b|, x the free vertices' coordinate, A's rows the
     * umbrellas of the rows (b the held vertices' share, negated) and then each free vertex
     * times the root of its weight (b its anchor's coordinate times the same). The three run in
     * step, each with its own scalars and its own stop, their vectors side by side (x, y, z of a
     * vertex together) so that one walk of the rings serves all three: the same arithmetic in the
     * same order as three solves one after the other, so the same positions to the last digit
     * (the walk, not the arithmetic, is what a solve costs: CutQualityBench's 24 cuts took 9.3 s
     * against 13.7 solved one after the other).
     */
    private void solve(double[] p, double[] anchor, double[] root) {
        int nf = freeCount, m = rows.length;
        double[] x = new double[3 * nf];
        int[] vertexOf = new int[nf];
        for (int v = 0; v < free.length; v++) {
            if (free[v] >= 0) {
                System.arraycopy(p, 3 * v, x, 3 * free[v], 3);
                vertexOf[free[v]] = v;
            }
        }
        // r = b - A x: the umbrellas as they are, negated, then the weighted offsets to the anchors.
        double[] r = new double[3 * (m + nf)];
        for (int i = 0; i < m; i++) {
            for (int k = 0; k < 3; k++) {
                r[3 * i + k] = -umbrella(p, k, rows[i]);
            }
        }
        for (int i = 0; i < nf; i++) {
            for (int k = 0; k < 3; k++) {
                r[3 * (m + i) + k] = root[i] * (anchor[3 * vertexOf[i] + k] - x[3 * i + k]);
            }
        }
        // Preconditioned by the normal equations' diagonal (Jacobi): the pull's weights range
        // from nothing at the seam to sixty at the band's edge, and the plain iteration took 4.4
        // times the base's iterations on the cut's random cases.
        double[] s = transposed(r, root);
        double[] z = scaled(s, root);
        double[] d = z.clone();
        double[] gamma = new double[3], start = new double[3];
        boolean[] active = new boolean[3];
        for (int k = 0; k < 3; k++) {
            gamma[k] = dot(s, z, k);
            start[k] = gamma[k];
        }
        double[] q = new double[3 * (m + nf)];
        for (int it = 0; it < MAX_ITERATIONS; it++) {
            boolean any = false;
            for (int k = 0; k < 3; k++) {
                active[k] = (it == 0 || active[k]) && gamma[k] > TOLERANCE * TOLERANCE * start[k] && gamma[k] > 0;
                any |= active[k];
            }
            if (!any) {
                break;
            }
            applied(d, q, root);
            for (int k = 0; k < 3; k++) {
                if (!active[k]) {
                    continue;
                }
                double qq = dot(q, q, k);
                if (!(qq > 0)) {
                    active[k] = false; // stopped, as the solve alone breaks out of its loop here
                    continue;
                }
                double alpha = gamma[k] / qq;
                for (int i = 0; i < nf; i++) {
                    x[3 * i + k] += alpha * d[3 * i + k];
                }
                for (int i = k; i < r.length; i += 3) {
                    r[i] -= alpha * q[i];
                }
            }
            s = transposed(r, root);
            z = scaled(s, root);
            for (int k = 0; k < 3; k++) {
                if (!active[k]) {
                    continue;
                }
                double next = dot(s, z, k);
                double beta = next / gamma[k];
                gamma[k] = next;
                for (int i = 0; i < nf; i++) {
                    d[3 * i + k] = z[3 * i + k] + beta * d[3 * i + k];
                }
            }
        }
        for (int i = 0; i < nf; i++) {
            System.arraycopy(x, 3 * i, p, 3 * vertexOf[i], 3);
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
        double[] out = new double[3 * freeCount];
        for (int i = 0; i < freeCount; i++) {
            for (int k = 0; k < 3; k++) {
                out[3 * i + k] = s[3 * i + k] / diagonal[i];
            }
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

    /** q = A d: the umbrellas of a displacement d of the free vertices alone, then d weighted (x, y, z side by side). */
    private void applied(double[] d, double[] q, double[] root) {
        for (int i = 0; i < rows.length; i++) {
            int v = rows[i];
            double sx = 0, sy = 0, sz = 0;
            for (int w : ring[v]) {
                int f = free[w];
                if (f >= 0) {
                    sx += d[3 * f];
                    sy += d[3 * f + 1];
                    sz += d[3 * f + 2];
                }
            }
            int len = ring[v].length, f = free[v];
            q[3 * i] = sx / len - (f >= 0 ? d[3 * f] : 0);
            q[3 * i + 1] = sy / len - (f >= 0 ? d[3 * f + 1] : 0);
            q[3 * i + 2] = sz / len - (f >= 0 ? d[3 * f + 2] : 0);
        }
        for (int i = 0, o = 3 * rows.length; i < freeCount; i++) {
            for (int k = 0; k < 3; k++) {
                q[o + 3 * i + k] = root[i] * d[3 * i + k];
            }
        }
    }

    /** A^T r (x, y, z side by side). */
    private double[] transposed(double[] r, double[] root) {
        double[] out = new double[3 * freeCount];
        for (int i = 0, o = 3 * rows.length; i < freeCount; i++) {
            for (int k = 0; k < 3; k++) {
                out[3 * i + k] = root[i] * r[o + 3 * i + k];
            }
        }
        for (int i = 0; i < rows.length; i++) {
            int v = rows[i], len = ring[v].length;
            double shx = r[3 * i] / len, shy = r[3 * i + 1] / len, shz = r[3 * i + 2] / len;
            for (int w : ring[v]) {
                int f = free[w];
                if (f >= 0) {
                    out[3 * f] += shx;
                    out[3 * f + 1] += shy;
                    out[3 * f + 2] += shz;
                }
            }
            int f = free[v];
            if (f >= 0) {
                out[3 * f] -= r[3 * i];
                out[3 * f + 1] -= r[3 * i + 1];
                out[3 * f + 2] -= r[3 * i + 2];
            }
        }
        return out;
    }

    /** The dot product of coordinate k's entries of a and b (x, y, z side by side). */
    private static double dot(double[] a, double[] b, int k) {
        double s = 0;
        for (int i = k; i < a.length; i += 3) {
            s += a[i] * b[i];
        }
        return s;
    }
}
