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
    private final double minX, minY, cell;
    private final int columns, rows;
    /** The triangles whose boxes meet bucket b: order[start[b]] .. order[start[b + 1] - 1]. */
    private final int[] start, order;

    DomainInterpolation(double[] x, double[] y, int[] tris) {
        this.x = x;
        this.y = y;
        this.tris = tris;
        double lx = Double.POSITIVE_INFINITY, ly = lx, hx = Double.NEGATIVE_INFINITY, hy = hx;
        for (int i = 0; i < x.length; i++) {
            lx = Math.min(lx, x[i]);
            ly = Math.min(ly, y[i]);
            hx = Math.max(hx, x[i]);
            hy = Math.max(hy, y[i]);
        }
        int count = tris.length / 3;
        double c = Math.max(Math.sqrt((hx - lx) * (hy - ly) / Math.max(1, count)), Math.max(hx - lx, hy - ly) / 1024);
        this.cell = c > 0 ? c : 1;
        this.minX = lx;
        this.minY = ly;
        this.columns = (int) Math.floor((hx - lx) / cell) + 1;
        this.rows = (int) Math.floor((hy - ly) / cell) + 1;
        int[] counts = new int[columns * rows + 1];
        for (int t = 0; t < count; t++) {
            forEachBucket(t, b -> counts[b + 1]++);
        }
        for (int b = 0; b < columns * rows; b++) {
            counts[b + 1] += counts[b];
        }
        int[] fill = counts.clone();
        int[] list = new int[counts[columns * rows]];
        for (int t = 0; t < count; t++) {
            int tri = t;
            forEachBucket(t, b -> list[fill[b]++] = tri);
        }
        this.start = counts;
        this.order = list;
    }

    private void forEachBucket(int t, java.util.function.IntConsumer action) {
        int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
        int c0 = column(Math.min(x[a], Math.min(x[b], x[c]))), c1 = column(Math.max(x[a], Math.max(x[b], x[c])));
        int r0 = row(Math.min(y[a], Math.min(y[b], y[c]))), r1 = row(Math.max(y[a], Math.max(y[b], y[c])));
        for (int r = r0; r <= r1; r++) {
            for (int cc = c0; cc <= c1; cc++) {
                action.accept(r * columns + cc);
            }
        }
    }

    private int column(double px) {
        return Math.min(columns - 1, Math.max(0, (int) Math.floor((px - minX) / cell)));
    }

    private int row(double py) {
        return Math.min(rows - 1, Math.max(0, (int) Math.floor((py - minY) / cell)));
    }

    /** {@code values} (one per point) at (px, py). */
    double at(double[] values, double px, double py) {
        int c = column(px), r = row(py);
        double bestOut = Double.POSITIVE_INFINITY, best = Double.NaN;
        // The query's bucket, then its neighbours: a query on the rim may fall just outside its triangle.
        for (int ring = 0; ring <= 1; ring++) {
            for (int rr = Math.max(0, r - ring); rr <= Math.min(rows - 1, r + ring); rr++) {
                for (int cc = Math.max(0, c - ring); cc <= Math.min(columns - 1, c + ring); cc++) {
                    if (ring == 1 && rr == r && cc == c) {
                        continue;
                    }
                    int b = rr * columns + cc;
                    for (int k = start[b]; k < start[b + 1]; k++) {
                        int t = order[k];
                        int i = tris[3 * t], j = tris[3 * t + 1], l = tris[3 * t + 2];
                        double det = (x[j] - x[i]) * (y[l] - y[i]) - (x[l] - x[i]) * (y[j] - y[i]);
                        if (det == 0) {
                            continue;
                        }
                        double u = ((x[j] - px) * (y[l] - py) - (x[l] - px) * (y[j] - py)) / det;
                        double v = ((x[l] - px) * (y[i] - py) - (x[i] - px) * (y[l] - py)) / det;
                        double w = 1 - u - v;
                        double out = Math.max(0, -Math.min(u, Math.min(v, w)));
                        if (out < bestOut) {
                            bestOut = out;
                            double uu = Math.max(0, u), vv = Math.max(0, v), ww = Math.max(0, w), sum = uu + vv + ww;
                            best = (uu * values[i] + vv * values[j] + ww * values[l]) / sum;
                            if (out == 0) {
                                return best;
                            }
                        }
                    }
                }
            }
        }
        return Double.isNaN(best) ? nearestValue(values, px, py) : best;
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
