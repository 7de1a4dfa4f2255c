package org.teddyx.geometry.remesh;

import java.util.Arrays;

/**
 * A uniform grid of cubic cells over items known by their bounding boxes (triangles, segments),
 * answering "which item is nearest to this point" by searching rings of cells outward until no
 * unsearched cell can hold anything nearer than the best found.
 */
final class UniformGrid {
    /** The squared distance from a query point to item {@code i}. */
    interface Distance {
        /**
         * The squared distance to item {@code i}, or any value of at least {@code bound} when it
         * is at least that far (so a cheap test can spare the exact one).
         */
        double squared(int item, double bound);
    }

    private final double x0, y0, z0, cell;
    private final int nx, ny, nz;
    private final int[] start;
    private final int[] items;
    /** The query that last measured each item, so that an item in many cells is measured once per query. */
    private final int[] seen;
    /** An absolute margin for squared distances, far above their rounding at this grid's size. */
    private final double roundingMargin;
    private int query;

    /**
     * @param boxes min x, y, z, max x, y, z of each item, flat
     * @param cell the cell side
     */
    UniformGrid(double[] boxes, double cell) {
        int n = boxes.length / 6;
        double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < 3; k++) {
                lo[k] = Math.min(lo[k], boxes[6 * i + k]);
                hi[k] = Math.max(hi[k], boxes[6 * i + 3 + k]);
            }
        }
        // No more cells than a few per item: a grid far finer than the items wastes memory.
        double extent = Math.max(hi[0] - lo[0], Math.max(hi[1] - lo[1], hi[2] - lo[2]));
        double size = cell > 0 ? cell : extent > 0 ? extent : 1;
        double limit = Math.max(16.0 * n, 4096);
        while (cells(hi[0] - lo[0], size) * cells(hi[1] - lo[1], size) * cells(hi[2] - lo[2], size) > limit) {
            size *= 1.5;
        }
        this.cell = size;
        this.roundingMargin = sq(1e-9 * extent);
        this.x0 = lo[0];
        this.y0 = lo[1];
        this.z0 = lo[2];
        this.nx = (int) cells(hi[0] - lo[0], size);
        this.ny = (int) cells(hi[1] - lo[1], size);
        this.nz = (int) cells(hi[2] - lo[2], size);
        int[] count = new int[nx * ny * nz + 1];
        for (int pass = 0; pass < 2; pass++) {
            int[] fill = pass == 0 ? null : Arrays.copyOf(count, count.length);
            int[] store = pass == 0 ? null : new int[count[count.length - 1]];
            for (int i = 0; i < n; i++) {
                int ax = ix(boxes[6 * i]), bx = ix(boxes[6 * i + 3]);
                int ay = iy(boxes[6 * i + 1]), by = iy(boxes[6 * i + 4]);
                int az = iz(boxes[6 * i + 2]), bz = iz(boxes[6 * i + 5]);
                for (int a = ax; a <= bx; a++) {
                    for (int b = ay; b <= by; b++) {
                        for (int c = az; c <= bz; c++) {
                            int k = (a * ny + b) * nz + c;
                            if (pass == 0) {
                                count[k + 1]++;
                            } else {
                                store[fill[k]++] = i;
                            }
                        }
                    }
                }
            }
            if (pass == 0) {
                for (int k = 1; k < count.length; k++) {
                    count[k] += count[k - 1];
                }
            } else {
                this.items = store;
                this.start = count;
                this.seen = new int[n];
                return;
            }
        }
        throw new AssertionError("unreachable");
    }

    /** The item nearest to (x, y, z) by {@code distance}, or -1 when there are none. */
    int nearest(double x, double y, double z, Distance distance) {
        return nearest(x, y, z, distance, -1);
    }

    /**
     * The item nearest to (x, y, z) by {@code distance}, or -1 when there are none, searched with
     * {@code hint} (an item, or -1) as the first bound: the remesher's vertex moves a little each
     * round, so the triangle it went to last time is nearly always the nearest or close to it.
     * Items measure against the hint's distance from the start, so that most stop at their cheap
     * lower bound. The item returned is the one the search without a hint returns: the cells and
     * items are visited in the same order and the first item strictly nearer than every one
     * before it is kept; only items farther than the hint (by more than rounding) go unmeasured,
     * and the nearest is never one of them; the search ends at the same ring, since it ends only
     * once something as near as the hint is found.
     */
    int nearest(double x, double y, double z, Distance distance, int hint) {
        int cx = ix(x), cy = iy(y), cz = iz(z);
        query++;
        int best = -1;
        double hinted = hint >= 0 ? distance.squared(hint, Double.POSITIVE_INFINITY) : Double.POSITIVE_INFINITY;
        // A margin above the hint's distance that rounding in a distance or its lower bound cannot cross.
        double bestSquared = hint >= 0 ? hinted + hinted * 1e-6 + roundingMargin : Double.POSITIVE_INFINITY;
        int rings = Math.max(nx, Math.max(ny, nz));
        for (int r = 0; r <= rings; r++) {
            for (int a = Math.max(0, cx - r); a <= Math.min(nx - 1, cx + r); a++) {
                for (int b = Math.max(0, cy - r); b <= Math.min(ny - 1, cy + r); b++) {
                    boolean shell = a == cx - r || a == cx + r || b == cy - r || b == cy + r;
                    // Inside the shell only the two cells at the ring's ends along z are new.
                    int step = shell ? 1 : Math.max(1, 2 * r);
                    for (int c = cz - r; c <= cz + r; c += step) {
                        if (c < 0 || c >= nz) {
                            continue;
                        }
                        int k = (a * ny + b) * nz + c;
                        for (int s = start[k]; s < start[k + 1]; s++) {
                            int item = items[s];
                            if (seen[item] != query) {
                                seen[item] = query;
                                double d = item == hint ? hinted : distance.squared(item, bestSquared);
                                if (d < bestSquared) {
                                    bestSquared = d;
                                    best = item;
                                }
                            }
                        }
                    }
                }
            }
            // Every point outside the searched block of cells is at least this far from the query.
            double reach = Math.min(free(x, x0, cx, r, nx), Math.min(free(y, y0, cy, r, ny), free(z, z0, cz, r, nz)));
            if (best >= 0 && bestSquared <= reach * reach && bestSquared <= hinted) {
                break;
            }
        }
        return best;
    }

    /**
     * The distance from coordinate u to the nearer face of the block of cells [c - r, c + r]
     * along one axis; infinite on a side where the block already reaches the grid's end.
     */
    private double free(double u, double origin, int c, int r, int n) {
        double lo = c - r <= 0 ? Double.POSITIVE_INFINITY : u - (origin + (c - r) * cell);
        double hi = c + r >= n - 1 ? Double.POSITIVE_INFINITY : origin + (c + r + 1) * cell - u;
        return Math.max(0, Math.min(lo, hi));
    }

    private static double cells(double extent, double size) {
        return Math.floor(Math.max(0, extent) / size) + 1;
    }

    private int ix(double x) {
        return clamp((int) Math.floor((x - x0) / cell), nx);
    }

    private int iy(double y) {
        return clamp((int) Math.floor((y - y0) / cell), ny);
    }

    private int iz(double z) {
        return clamp((int) Math.floor((z - z0) / cell), nz);
    }

    private static double sq(double v) {
        return v * v;
    }

    private static int clamp(int i, int n) {
        return Math.max(0, Math.min(n - 1, i));
    }
}
