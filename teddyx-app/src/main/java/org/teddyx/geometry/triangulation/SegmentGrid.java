package org.teddyx.geometry.triangulation;

import java.util.Arrays;
import org.teddyx.geometry.predicates.Segments;

/**
 * A uniform grid of segments (about one polygon vertex per cell) answering "does any segment
 * touch this one" by looking only at the cells the query passes through. The convex split keeps
 * the polygon's edges and every diagonal added so far in it. A segment is entered in every cell
 * its column span and row span (padded by a cell against rounding) can reach, so two segments
 * that meet always share a cell; the test itself is exact ({@link Segments#intersect}).
 */
final class SegmentGrid {
    private final double[] x;
    private final double[] y;
    private final double minX, minY, cellSize;
    private final int columns, rows;
    private final int[] head;
    private int[] entryNext = new int[64];
    private int[] entrySegment = new int[64];
    private int entries;
    private int[] from = new int[64];
    private int[] to = new int[64];
    private int segments;
    private int[] seen = new int[64];
    private int query;

    SegmentGrid(double[] x, double[] y) {
        this.x = x;
        this.y = y;
        int n = x.length;
        double loX = Double.POSITIVE_INFINITY, loY = Double.POSITIVE_INFINITY;
        double hiX = Double.NEGATIVE_INFINITY, hiY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            loX = Math.min(loX, x[i]);
            hiX = Math.max(hiX, x[i]);
            loY = Math.min(loY, y[i]);
            hiY = Math.max(hiY, y[i]);
        }
        double w = Math.max(hiX - loX, Double.MIN_NORMAL), h = Math.max(hiY - loY, Double.MIN_NORMAL);
        // About n cells; never more than 3n + 1 however thin the box (a cell is at least 1/n of its longer side).
        double size = Math.max(Math.sqrt(w * h / Math.max(1, n)), Math.max(w, h) / Math.max(1, n));
        minX = loX;
        minY = loY;
        cellSize = size;
        columns = (int) Math.floor(w / size) + 1;
        rows = (int) Math.floor(h / size) + 1;
        head = new int[columns * rows];
        Arrays.fill(head, -1);
    }

    /** Adds the segment between vertices a and b; returns its id. */
    int add(int a, int b) {
        if (segments == from.length) {
            from = Arrays.copyOf(from, 2 * segments);
            to = Arrays.copyOf(to, 2 * segments);
            seen = Arrays.copyOf(seen, 2 * segments);
        }
        int id = segments++;
        from[id] = a;
        to[id] = b;
        visitCells(a, b, id, -1, -1);
        return id;
    }

    /** True when some stored segment not incident to a or b touches the closed segment a-b. */
    boolean blocks(int a, int b) {
        query++;
        return visitCells(a, b, -1, a, b);
    }

    /** Enters {@code id} in each cell of segment a-b, or (id &lt; 0) tests the cells' segments. */
    private boolean visitCells(int a, int b, int id, int qa, int qb) {
        double x0 = x[a], y0 = y[a], x1 = x[b], y1 = y[b];
        if (x0 > x1) {
            double t = x0;
            x0 = x1;
            x1 = t;
            t = y0;
            y0 = y1;
            y1 = t;
        }
        int c0 = column(x0), c1 = column(x1);
        for (int c = c0; c <= c1; c++) {
            double lo = c == c0 ? x0 : minX + c * cellSize;
            double hi = c == c1 ? x1 : minX + (c + 1) * cellSize;
            double ya = yAt(x0, y0, x1, y1, lo), yb = yAt(x0, y0, x1, y1, hi);
            int r0 = Math.max(0, row(Math.min(ya, yb)) - 1), r1 = Math.min(rows - 1, row(Math.max(ya, yb)) + 1);
            for (int r = r0; r <= r1; r++) {
                int cell = r * columns + c;
                if (id >= 0) {
                    enter(cell, id);
                } else if (cellBlocks(cell, qa, qb)) {
                    return true;
                }
            }
        }
        return false;
    }

    private boolean cellBlocks(int cell, int a, int b) {
        for (int e = head[cell]; e >= 0; e = entryNext[e]) {
            int s = entrySegment[e];
            if (seen[s] == query) {
                continue;
            }
            seen[s] = query;
            int p = from[s], q = to[s];
            if (p == a || p == b || q == a || q == b) {
                continue;
            }
            if (Segments.intersect(x[a], y[a], x[b], y[b], x[p], y[p], x[q], y[q])) {
                return true;
            }
        }
        return false;
    }

    private void enter(int cell, int id) {
        if (entries == entryNext.length) {
            entryNext = Arrays.copyOf(entryNext, 2 * entries);
            entrySegment = Arrays.copyOf(entrySegment, 2 * entries);
        }
        entrySegment[entries] = id;
        entryNext[entries] = head[cell];
        head[cell] = entries++;
    }

    private static double yAt(double x0, double y0, double x1, double y1, double at) {
        if (x1 == x0) {
            return at <= x0 ? y0 : y1;
        }
        double t = Math.max(0, Math.min(1, (at - x0) / (x1 - x0)));
        return y0 + t * (y1 - y0);
    }

    private int column(double v) {
        return (int) Math.max(0, Math.min(columns - 1, Math.floor((v - minX) / cellSize)));
    }

    private int row(double v) {
        return (int) Math.max(0, Math.min(rows - 1, Math.floor((v - minY) / cellSize)));
    }
}
