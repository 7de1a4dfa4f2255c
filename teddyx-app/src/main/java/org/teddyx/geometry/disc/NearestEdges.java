package org.teddyx.geometry.disc;

/**
 * The edges of a closed polygon in square buckets (each in every bucket its box meets), to find
 * the edge nearest a query without measuring them all: the buckets are searched in rings
 * outwards until the nearest found is nearer than any bucket not yet searched, where the nearest
 * point of any other edge would lie. Ties go to the lowest index, as a scan in order gives them.
 */
final class NearestEdges {
    /** Measures the squared distance from a query to edge i (the caller's arithmetic, kept as it is). */
    interface Distance {
        double squared(int edge, double px, double py);
    }

    private final PlaneBuckets buckets;

    /** The polygon's edges, edge i from point i to point i + 1 (the last back to the first). */
    NearestEdges(double[] x, double[] y) {
        int n = x.length;
        double perimeter = 0;
        for (int i = 0; i < n; i++) {
            int j = i + 1 == n ? 0 : i + 1;
            perimeter += Math.hypot(x[j] - x[i], y[j] - y[i]);
        }
        // Buckets of about two edges' length: an edge meets a few, a bucket holds a few.
        this.buckets = new PlaneBuckets(n, (i, out) -> {
            int j = i + 1 == n ? 0 : i + 1;
            out[0] = Math.min(x[i], x[j]);
            out[1] = Math.min(y[i], y[j]);
            out[2] = Math.max(x[i], x[j]);
            out[3] = Math.max(y[i], y[j]);
        }, 2 * perimeter / Math.max(1, n), 512);
    }

    /** The nearest edge to (px, py) by {@code distance}; its squared distance is left in {@code best[0]}. */
    int nearest(double px, double py, Distance distance, double[] best) {
        int found = buckets.nearest(px, py, i -> distance.squared(i, px, py));
        best[0] = distance.squared(found, px, py);
        return found;
    }
}
