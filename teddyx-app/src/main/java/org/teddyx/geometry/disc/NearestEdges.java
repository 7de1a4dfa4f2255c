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

    private final double minX, minY, cell;
    private final int columns, rows;
    private final int[] start, order;

    /** The polygon's edges, edge i from point i to point i + 1 (the last back to the first). */
    NearestEdges(double[] x, double[] y) {
        int n = x.length;
        double lx = Double.POSITIVE_INFINITY, ly = lx, hx = Double.NEGATIVE_INFINITY, hy = hx, perimeter = 0;
        for (int i = 0; i < n; i++) {
            int j = i + 1 == n ? 0 : i + 1;
            lx = Math.min(lx, x[i]);
            ly = Math.min(ly, y[i]);
            hx = Math.max(hx, x[i]);
            hy = Math.max(hy, y[i]);
            perimeter += Math.hypot(x[j] - x[i], y[j] - y[i]);
        }
        // Buckets of about two edges' length: an edge meets a few, a bucket holds a few.
        double c = Math.max(2 * perimeter / Math.max(1, n), Math.max(hx - lx, hy - ly) / 512);
        this.cell = c > 0 ? c : 1;
        this.minX = lx;
        this.minY = ly;
        this.columns = (int) Math.floor((hx - lx) / cell) + 1;
        this.rows = (int) Math.floor((hy - ly) / cell) + 1;
        int[] count = new int[columns * rows + 1];
        for (int i = 0; i < n; i++) {
            forEachBucket(x, y, i, b -> count[b + 1]++);
        }
        for (int b = 0; b < columns * rows; b++) {
            count[b + 1] += count[b];
        }
        int[] fill = count.clone();
        int[] list = new int[count[columns * rows]];
        for (int i = 0; i < n; i++) {
            int edge = i;
            forEachBucket(x, y, i, b -> list[fill[b]++] = edge);
        }
        this.start = count;
        this.order = list;
    }

    /** Calls {@code action} with every bucket edge i's box meets. */
    private void forEachBucket(double[] x, double[] y, int i, java.util.function.IntConsumer action) {
        int j = i + 1 == x.length ? 0 : i + 1;
        int c0 = column(Math.min(x[i], x[j])), c1 = column(Math.max(x[i], x[j]));
        int r0 = row(Math.min(y[i], y[j])), r1 = row(Math.max(y[i], y[j]));
        for (int r = r0; r <= r1; r++) {
            for (int c = c0; c <= c1; c++) {
                action.accept(r * columns + c);
            }
        }
    }

    private int column(double px) {
        return Math.min(columns - 1, Math.max(0, (int) Math.floor((px - minX) / cell)));
    }

    private int row(double py) {
        return Math.min(rows - 1, Math.max(0, (int) Math.floor((py - minY) / cell)));
    }

    /** The nearest edge to (px, py) by {@code distance}; its squared distance is left in {@code best[0]}. */
    int nearest(double px, double py, Distance distance, double[] best) {
        int c = column(px), r = row(py);
        double d2Best = Double.POSITIVE_INFINITY;
        int found = -1;
        for (int ring = 0; ; ring++) {
            for (int rr = Math.max(0, r - ring); rr <= Math.min(rows - 1, r + ring); rr++) {
                boolean edgeRow = Math.abs(rr - r) == ring;
                for (int cc = Math.max(0, c - ring); cc <= Math.min(columns - 1, c + ring); cc++) {
                    if (!edgeRow && Math.abs(cc - c) != ring) {
                        continue;
                    }
                    int b = rr * columns + cc;
                    for (int k = start[b]; k < start[b + 1]; k++) {
                        int i = order[k];
                        if (i == found) {
                            continue;
                        }
                        double d2 = distance.squared(i, px, py);
                        if (d2 < d2Best || (d2 == d2Best && i < found)) {
                            d2Best = d2;
                            found = i;
                        }
                    }
                }
            }
            if ((found >= 0 && Math.sqrt(d2Best) < ring * cell) || ring > columns + rows) {
                best[0] = d2Best;
                return found;
            }
        }
    }
}
