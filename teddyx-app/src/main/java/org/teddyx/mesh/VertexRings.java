package org.teddyx.mesh;

/** The one-ring of every vertex of a closed manifold triangle mesh, for the smoothing steps. */
public final class VertexRings {
    private VertexRings() {}

    /**
     * Each vertex's neighbours (once each) over {@code vertices} vertices. In a closed manifold
     * each corner's next vertex is a distinct neighbour of its vertex, so the corners give every
     * ring exactly.
     */
    public static int[][] of(int[] triangles, int vertices) {
        int[] count = new int[vertices];
        for (int t : triangles) {
            count[t]++;
        }
        int[][] out = new int[vertices][];
        for (int v = 0; v < vertices; v++) {
            out[v] = new int[count[v]];
        }
        int[] fill = new int[vertices];
        for (int c = 0; c < triangles.length; c++) {
            int v = triangles[c];
            out[v][fill[v]++] = triangles[c - c % 3 + (c % 3 + 1) % 3];
        }
        return out;
    }

    /**
     * One umbrella step: each vertex moved {@code factor * weight[v]} of the way from {@code from}
     * towards its ring's mean, into {@code to} (x, y, z per vertex); a vertex of weight 0 stays.
     */
    public static void umbrellaStep(double[] from, double[] to, int[][] rings, double[] weight, double factor) {
        System.arraycopy(from, 0, to, 0, from.length);
        for (int v = 0; v < weight.length; v++) {
            if (weight[v] == 0 || rings[v].length == 0) {
                continue;
            }
            for (int k = 0; k < 3; k++) {
                double mean = 0;
                for (int w : rings[v]) {
                    mean += from[3 * w + k];
                }
                mean /= rings[v].length;
                to[3 * v + k] = from[3 * v + k] + factor * weight[v] * (mean - from[3 * v + k]);
            }
        }
    }
}
