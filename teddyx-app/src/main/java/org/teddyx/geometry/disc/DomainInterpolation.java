package org.teddyx.geometry.disc;

/**
 * Values known at the points of a planar triangulation, read anywhere over it: linearly within
 * the triangle that holds the query, or, for a query a rounding's width outside every triangle
 * (on the rim, where another domain's points lie on the same polyline), in the nearest triangle
 * with the query's barycentric coordinates clamped into it.
 */
final class DomainInterpolation {
    private final double[] x, y;
    private final int[] tris;
    private final PlaneBuckets buckets;

    DomainInterpolation(double[] x, double[] y, int[] tris) {
        this.x = x;
        this.y = y;
        this.tris = tris;
        int count = tris.length / 3;
        this.buckets = new PlaneBuckets(count, (t, out) -> {
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            out[0] = Math.min(x[a], Math.min(x[b], x[c]));
            out[1] = Math.min(y[a], Math.min(y[b], y[c]));
            out[2] = Math.max(x[a], Math.max(x[b], x[c]));
            out[3] = Math.max(y[a], Math.max(y[b], y[c]));
        }, PlaneBuckets.cellFor(x, y, count), 1024);
    }

    /** {@code values} (one per point) at (px, py). */
    double at(double[] values, double px, double py) {
        // The triangles listed in the query's bucket and its neighbours (a query on the rim may
        // fall just outside its triangle): the one that holds it, else the one it is least outside.
        double[] best = {Double.POSITIVE_INFINITY, Double.NaN};
        for (int rings = 0; rings <= 1 && best[0] > 0; rings++) {
            buckets.forEachNear(px, py, rings, t -> measure(t, values, px, py, best));
        }
        return Double.isNaN(best[1]) ? nearestValue(values, px, py) : best[1];
    }

    /** Keeps in {@code best} (how far outside, value) triangle t's if the query is less outside it than any before. */
    private void measure(int t, double[] values, double px, double py, double[] best) {
        if (best[0] == 0) {
            return;
        }
        int i = tris[3 * t], j = tris[3 * t + 1], l = tris[3 * t + 2];
        double det = (x[j] - x[i]) * (y[l] - y[i]) - (x[l] - x[i]) * (y[j] - y[i]);
        if (det == 0) {
            return;
        }
        double u = ((x[j] - px) * (y[l] - py) - (x[l] - px) * (y[j] - py)) / det;
        double v = ((x[l] - px) * (y[i] - py) - (x[i] - px) * (y[l] - py)) / det;
        double w = 1 - u - v;
        double out = Math.max(0, -Math.min(u, Math.min(v, w)));
        if (out < best[0]) {
            best[0] = out;
            double uu = Math.max(0, u), vv = Math.max(0, v), ww = Math.max(0, w);
            best[1] = (uu * values[i] + vv * values[j] + ww * values[l]) / (uu + vv + ww);
        }
    }

    private double nearestValue(double[] values, double px, double py) {
        double best = Double.POSITIVE_INFINITY, value = 0;
        for (int i = 0; i < x.length; i++) {
            double d = (x[i] - px) * (x[i] - px) + (y[i] - py) * (y[i] - py);
            if (d < best) {
                best = d;
                value = values[i];
            }
        }
        return value;
    }
}
