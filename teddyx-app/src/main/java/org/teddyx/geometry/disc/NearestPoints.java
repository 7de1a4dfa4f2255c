package org.teddyx.geometry.disc;

/**
 * Points of the plane in square buckets, to find the nearest to a query in about constant time:
 * the buckets are searched in rings outwards until the nearest found is nearer than any bucket
 * not yet searched. Ties go to the lowest index, as a scan in index order would give them.
 */
final class NearestPoints {
    private final double[] x, y;
    private final double minX, minY, cell;
    private final int columns, rows;
    /** The points of bucket b: order[start[b]] .. order[start[b + 1] - 1]. */
    private final int[] start, order;

    /** The points (x[i], y[i]), at least one, finite, about one to a bucket. */
    NearestPoints(double[] x, double[] y) {
        if (x.length == 0) {
            throw new IllegalArgumentException("need at least one point");
        }
        this.x = x.clone();
        this.y = y.clone();
        double lx = Double.POSITIVE_INFINITY, ly = lx, hx = Double.NEGATIVE_INFINITY, hy = hx;
        for (int i = 0; i < x.length; i++) {
            lx = Math.min(lx, x[i]);
            ly = Math.min(ly, y[i]);
            hx = Math.max(hx, x[i]);
            hy = Math.max(hy, y[i]);
        }
        // About one point to a bucket where they are spread evenly, and never more buckets than points.
        double w = hx - lx, h = hy - ly;
        double c = Math.max(Math.sqrt(w * h / x.length), Math.max(w, h) / x.length);
        c = c > 0 ? c : 1;
        this.cell = c;
        this.minX = lx;
        this.minY = ly;
        this.columns = (int) Math.floor((hx - lx) / c) + 1;
        this.rows = (int) Math.floor((hy - ly) / c) + 1;
        int[] count = new int[columns * rows + 1];
        for (int i = 0; i < x.length; i++) {
            count[bucket(x[i], y[i]) + 1]++;
        }
        for (int b = 0; b < columns * rows; b++) {
            count[b + 1] += count[b];
        }
        this.start = count.clone();
        this.order = new int[x.length];
        for (int i = 0; i < x.length; i++) {
            order[count[bucket(x[i], y[i])]++] = i;
        }
    }

    private int column(double px) {
        return Math.min(columns - 1, Math.max(0, (int) Math.floor((px - minX) / cell)));
    }

    private int row(double py) {
        return Math.min(rows - 1, Math.max(0, (int) Math.floor((py - minY) / cell)));
    }

    private int bucket(double px, double py) {
        return row(py) * columns + column(px);
    }

    /** The index of the point nearest (px, py). */
    int nearest(double px, double py) {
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
                        double dx = x[i] - px, dy = y[i] - py, d2 = dx * dx + dy * dy;
                        if (d2 < best || (d2 == best && i < found)) {
                            best = d2;
                            found = i;
                        }
                    }
                }
            }
            // The buckets not yet searched lie at least ring cells away (further for a query off the
            // grid, whose bucket is the nearest border one). Strictly nearer, so that a tie there
            // cannot take a lower index.
            if (found >= 0 && Math.sqrt(best) < ring * cell) {
                return found;
            }
            if (ring > columns + rows) {
                return found;
            }
        }
    }
}
