package org.teddyx.geometry.disc;

import java.util.function.IntConsumer;
import java.util.function.IntToDoubleFunction;

/**
 * Items of the plane (points, edges, triangles) in square buckets, each item in every bucket its
 * box meets, for the disc inflation's searches: the nearest item to a query, searched in rings of
 * buckets outwards until the nearest found is nearer than any bucket not yet searched (an item's
 * nearest point to the query lies in its box, so in a bucket it is listed in); or every item listed
 * within a few rings of a query. Ties go to the lowest index, as a scan in order gives them.
 */
final class PlaneBuckets {
    /** The box of item i: writes min x, min y, max x, max y into {@code out}. */
    interface Box {
        void of(int item, double[] out);
    }

    private final double minX, minY, cell;
    private final int columns, rows;
    /** The items of bucket b: order[start[b]] .. order[start[b + 1] - 1], in increasing index. */
    private final int[] start, order;

    /**
     * {@code count} items with boxes from {@code box}, in buckets of {@code cell} (positive) over
     * the items' extent, at most {@code maxPerSide} buckets a side.
     */
    PlaneBuckets(int count, Box box, double cell, int maxPerSide) {
        double[] b = new double[4];
        double lx = Double.POSITIVE_INFINITY, ly = lx, hx = Double.NEGATIVE_INFINITY, hy = hx;
        for (int i = 0; i < count; i++) {
            box.of(i, b);
            lx = Math.min(lx, b[0]);
            ly = Math.min(ly, b[1]);
            hx = Math.max(hx, b[2]);
            hy = Math.max(hy, b[3]);
        }
        double c = Math.max(cell, Math.max(hx - lx, hy - ly) / maxPerSide);
        this.cell = c > 0 ? c : 1;
        this.minX = lx;
        this.minY = ly;
        this.columns = (int) Math.floor((hx - lx) / this.cell) + 1;
        this.rows = (int) Math.floor((hy - ly) / this.cell) + 1;
        int[] counts = new int[columns * rows + 1];
        for (int i = 0; i < count; i++) {
            box.of(i, b);
            forEachBucket(b, k -> counts[k + 1]++);
        }
        for (int k = 0; k < columns * rows; k++) {
            counts[k + 1] += counts[k];
        }
        int[] fill = counts.clone();
        int[] list = new int[counts[columns * rows]];
        for (int i = 0; i < count; i++) {
            box.of(i, b);
            int item = i;
            forEachBucket(b, k -> list[fill[k]++] = item);
        }
        this.start = counts;
        this.order = list;
    }

    /** A cell for about one of {@code items} items to a bucket over the box of the points (x[i], y[i]). */
    static double cellFor(double[] x, double[] y, int items) {
        double lx = Double.POSITIVE_INFINITY, ly = lx, hx = Double.NEGATIVE_INFINITY, hy = hx;
        for (int i = 0; i < x.length; i++) {
            lx = Math.min(lx, x[i]);
            ly = Math.min(ly, y[i]);
            hx = Math.max(hx, x[i]);
            hy = Math.max(hy, y[i]);
        }
        return Math.sqrt((hx - lx) * (hy - ly) / Math.max(1, items));
    }

    private void forEachBucket(double[] box, IntConsumer action) {
        int c0 = column(box[0]), c1 = column(box[2]), r0 = row(box[1]), r1 = row(box[3]);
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

    /**
     * The item nearest (px, py) by {@code squared} (its squared distance to the query), or -1 for
     * none; an item met in several buckets is measured again, to the same value.
     */
    int nearest(double px, double py, IntToDoubleFunction squared) {
        int c = column(px), r = row(py);
        double best = Double.POSITIVE_INFINITY;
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
                        double d2 = squared.applyAsDouble(i);
                        if (d2 < best || (d2 == best && i < found)) {
                            best = d2;
                            found = i;
                        }
                    }
                }
            }
            // The buckets not yet searched lie at least ring cells away (further for a query off
            // the grid, whose bucket is the nearest border one); strictly nearer, so that a tie
            // there cannot take a lower index.
            if ((found >= 0 && Math.sqrt(best) < ring * cell) || ring > columns + rows) {
                return found;
            }
        }
    }

    /** Calls {@code action} with every item listed in the query's bucket and the {@code rings} rings round it (an item once a bucket). */
    void forEachNear(double px, double py, int rings, IntConsumer action) {
        int c = column(px), r = row(py);
        for (int rr = Math.max(0, r - rings); rr <= Math.min(rows - 1, r + rings); rr++) {
            for (int cc = Math.max(0, c - rings); cc <= Math.min(columns - 1, c + rings); cc++) {
                int b = rr * columns + cc;
                for (int k = start[b]; k < start[b + 1]; k++) {
                    action.accept(order[k]);
                }
            }
        }
    }
}
