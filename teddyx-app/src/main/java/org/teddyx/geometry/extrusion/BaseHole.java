package org.teddyx.geometry.extrusion;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.teddyx.mesh.TriangleMesh;

/**
 * The hole the base loop opens: the loop projected along z onto the figure's front sheet (the
 * sheet seen first from +z; the back one, seen first from -z, on request) and the surface inside
 * it taken away. A vertex inside the loop in x-y belongs to the sheet when no other part of the
 * surface lies over it; the triangles across the loop are clipped where their edges cross it, as
 * a cut clips them at its fence, and a vertex the loop passes within a fifth of an edge of is
 * moved onto it instead, so the rim has no sliver. The rim is the one loop of open edges left,
 * in the kept triangles' direction.
 */
final class BaseHole {
    /** How near a vertex, as a share of the edge, the loop moves it instead of clipping. */
    static final double SNAP = 0.2;
    /** The most points of the loop tested for lying over the figure. */
    static final int MAX_SAMPLES = 20_000;

    private final TriangleMesh figure;
    private final BaseLoop loop;
    private final boolean back;
    /** The figure as it was, seen along z. */
    final FigureShadow shadow;
    /** Positions, x, y, z per vertex, growing with the crossings. */
    double[] p;
    /** The kept triangles. */
    int[] triangles;
    /** Colours per vertex when the figure is painted, else null. */
    int[] color;
    /** The rim, vertex indices in the kept triangles' direction. */
    int[] rim;
    /** The mean edge length of the surface taken away. */
    double spacing;
    /** The rim, x, y, z per point in the rim's direction, as the loop cut it. */
    double[] outline;
    private int[] side;
    private int vertices;

    private BaseHole(TriangleMesh figure, BaseLoop loop, boolean back) {
        this.figure = figure;
        this.loop = loop;
        this.back = back;
        this.shadow = new FigureShadow(figure);
    }

    /**
     * Opens the hole of {@code loop} in {@code figure}'s front sheet (its back one with {@code back}).
     *
     * @throws InvalidExtrusionException when the loop misses the figure, crosses its outline,
     * holds no vertex of the sheet, or opens it in more than one place
     */
    static BaseHole open(TriangleMesh figure, BaseLoop loop, boolean back) {
        BaseHole h = new BaseHole(figure, loop, back);
        h.requireOverFigure();
        h.classify();
        h.snapNearVertices();
        h.clip();
        h.findRim();
        h.outline = h.rimPositions();
        return h;
    }

    private double[] rimPositions() {
        double[] out = new double[3 * rim.length];
        for (int i = 0; i < rim.length; i++) {
            System.arraycopy(p, 3 * rim[i], out, 3 * i, 3);
        }
        return out;
    }

    private String sheet() {
        return back ? "back" : "front";
    }

    /**
     * Every point of the loop, sampled at half the figure's edge length along it (at most
     * {@link #MAX_SAMPLES} samples, further apart on a longer loop), lies over the figure.
     */
    private void requireOverFigure() {
        int n = loop.size();
        double perimeter = 0;
        for (int i = 0; i < n; i++) {
            perimeter += edge(i);
        }
        double step = Math.max(0.5 * meanEdge(), perimeter / MAX_SAMPLES);
        int samples = Math.max(1, (int) Math.ceil(perimeter / step));
        step = perimeter / samples;
        boolean over = false, missed = false, previous = false;
        int change = -1, j = 0;
        double start = 0;
        // The samples walked in order along the loop's edges, the first change from over the
        // figure to off it (or back) kept.
        for (int i = 0; i < n && j < samples; i++) {
            double length = edge(i);
            int k = (i + 1) % n;
            for (; j < samples && (j * step < start + length || i == n - 1); j++) {
                double t = length > 0 ? Math.min(1, (j * step - start) / length) : 0;
                double qx = loop.x(i) + t * (loop.x(k) - loop.x(i)), qy = loop.y(i) + t * (loop.y(k) - loop.y(i));
                boolean here = !Double.isNaN(shadow.sheetHeight(qx, qy, back));
                if (j > 0 && here != previous && change < 0) {
                    change = j - 1;
                }
                over |= here;
                missed |= !here;
                previous = here;
            }
            start += length;
        }
        if (!over) {
            throw new InvalidExtrusionException("the base loop misses the figure: seen along z, none of it lies over the figure");
        }
        if (missed) {
            // Where the loop crosses the outline: between the first two samples either side of it
            // (the last and the first when the change is there), narrowed down along the loop.
            double lo = change < 0 ? (samples - 1) * step : change * step, hi = lo + step;
            boolean loOver = overFigure(lo, perimeter);
            for (int k = 0; k < 50; k++) {
                double mid = 0.5 * (lo + hi);
                if (overFigure(mid, perimeter) == loOver) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            double[] q = pointAt(hi, perimeter);
            throw new InvalidExtrusionException(String.format(Locale.ROOT,
                    "the base loop crosses the figure's outline near (%.6g, %.6g); draw it inside the figure", q[0], q[1]));
        }
    }

    /** Whether the point {@code along} the loop's length ({@code perimeter}) from its first point lies over the figure's sheet. */
    private boolean overFigure(double along, double perimeter) {
        double[] q = pointAt(along, perimeter);
        return !Double.isNaN(shadow.sheetHeight(q[0], q[1], back));
    }

    /** The point {@code along} the loop's length ({@code perimeter}) from its first point, taken round the loop. */
    private double[] pointAt(double along, double perimeter) {
        int n = loop.size();
        double a = along % perimeter;
        if (a < 0) {
            a += perimeter;
        }
        for (int i = 0; i < n; i++) {
            double length = edge(i);
            if (a <= length || i == n - 1) {
                int k = (i + 1) % n;
                double s = length > 0 ? Math.min(1, a / length) : 0;
                return new double[] {loop.x(i) + s * (loop.x(k) - loop.x(i)), loop.y(i) + s * (loop.y(k) - loop.y(i))};
            }
            a -= length;
        }
        throw new AssertionError("unreachable");
    }

    private double edge(int i) {
        int k = (i + 1) % loop.size();
        return Math.hypot(loop.x(k) - loop.x(i), loop.y(k) - loop.y(i));
    }

    /**
     * Each vertex's side: -1 inside the loop on the sheet (taken away), +1 elsewhere. The
     * vertices inside the loop in x-y fall into connected pieces (the front sheet's, the back's);
     * a piece is the sheet's when the sheet's height over its first vertex is that vertex's own.
     */
    private void classify() {
        int n = figure.vertexCount();
        p = figure.positions().clone();
        color = figure.hasColors() ? figure.colors().clone() : null;
        vertices = n;
        side = new int[n];
        boolean[] candidate = new boolean[n];
        for (int v = 0; v < n; v++) {
            candidate[v] = loop.side(p[3 * v], p[3 * v + 1]) > 0;
            side[v] = 1;
        }
        int[][] rings = org.teddyx.mesh.VertexRings.of(figure.triangles(), n);
        double[] b = figure.bounds();
        double tolerance = 1e-7 * Math.hypot(Math.hypot(b[3] - b[0], b[4] - b[1]), b[5] - b[2]);
        boolean[] seen = new boolean[n];
        int taken = 0;
        for (int start = 0; start < n; start++) {
            if (!candidate[start] || seen[start]) {
                continue;
            }
            List<Integer> piece = new ArrayList<>();
            ArrayDeque<Integer> queue = new ArrayDeque<>();
            queue.add(start);
            seen[start] = true;
            while (!queue.isEmpty()) {
                int v = queue.poll();
                piece.add(v);
                for (int w : rings[v]) {
                    if (candidate[w] && !seen[w]) {
                        seen[w] = true;
                        queue.add(w);
                    }
                }
            }
            double sheet = shadow.sheetHeight(p[3 * start], p[3 * start + 1], back);
            if (Math.abs(sheet - p[3 * start + 2]) <= tolerance) {
                for (int v : piece) {
                    side[v] = -1;
                }
                taken += piece.size();
            }
        }
        if (taken == 0) {
            throw new InvalidExtrusionException("the base loop holds no vertex of the figure's " + sheet()
                    + " surface; draw it larger than the figure's triangles there");
        }
    }

    /** Moves each vertex that an edge's crossing of the loop lies close to onto the loop there. */
    private void snapNearVertices() {
        int[] t = figure.triangles();
        double[] bestShare = new double[vertices];
        Arrays.fill(bestShare, SNAP);
        double[] snapped = new double[3 * vertices];
        boolean[] snap = new boolean[vertices];
        for (int c = 0; c < t.length; c++) {
            int u = t[c], v = t[c - c % 3 + (c % 3 + 1) % 3];
            if (u > v || side[u] * side[v] >= 0) {
                continue; // each crossed edge once, from its lower vertex
            }
            double share = crossing(u, v);
            if (Double.isNaN(share)) {
                continue;
            }
            int near = share <= 0.5 ? u : v;
            double distance = Math.min(share, 1 - share);
            if (distance < bestShare[near]) {
                bestShare[near] = distance;
                snap[near] = true;
                for (int k = 0; k < 3; k++) {
                    snapped[3 * near + k] = p[3 * u + k] + share * (p[3 * v + k] - p[3 * u + k]);
                }
            }
        }
        for (int v = 0; v < vertices; v++) {
            if (snap[v]) {
                System.arraycopy(snapped, 3 * v, p, 3 * v, 3);
                side[v] = 0;
            }
        }
    }

    private double crossing(int u, int v) {
        return loop.crossing(p[3 * u], p[3 * u + 1], p[3 * v], p[3 * v + 1]);
    }

    /**
     * Keeps the triangles outside the hole, clipped: one with corners on both sides keeps the
     * polygon of its kept corners and its edges' crossings (split along its shorter diagonal when
     * four), the crossing shared by the edge's two triangles. One with all its corners on the loop
     * goes when its centre lies inside it.
     */
    private void clip() {
        int[] t = figure.triangles();
        Map<Long, Integer> crossings = new HashMap<>();
        List<double[]> added = new ArrayList<>();
        List<Integer> addedColor = new ArrayList<>();
        int[] out = new int[2 * t.length];
        int m = 0;
        int[] polygon = new int[4];
        double taken = 0;
        int takenEdges = 0;
        for (int f = 0; f < t.length; f += 3) {
            boolean anyKept = false, anyTaken = false;
            for (int k = 0; k < 3; k++) {
                anyKept |= side[t[f + k]] > 0;
                anyTaken |= side[t[f + k]] < 0;
            }
            if (anyTaken || !anyKept) {
                for (int k = 0; k < 3; k++) {
                    taken += length(t[f + k], t[f + (k + 1) % 3], added);
                }
                takenEdges += 3;
            }
            if (!anyTaken && !anyKept) {
                double cx = (p[3 * t[f]] + p[3 * t[f + 1]] + p[3 * t[f + 2]]) / 3;
                double cy = (p[3 * t[f] + 1] + p[3 * t[f + 1] + 1] + p[3 * t[f + 2] + 1]) / 3;
                if (loop.side(cx, cy) < 0) {
                    out[m++] = t[f];
                    out[m++] = t[f + 1];
                    out[m++] = t[f + 2];
                }
                continue;
            }
            if (!anyKept) {
                continue;
            }
            if (!anyTaken) {
                out[m++] = t[f];
                out[m++] = t[f + 1];
                out[m++] = t[f + 2];
                continue;
            }
            int corners = 0;
            for (int k = 0; k < 3; k++) {
                int a = t[f + k], b = t[f + (k + 1) % 3];
                if (side[a] >= 0) {
                    polygon[corners++] = a;
                }
                if (side[a] * side[b] < 0) {
                    long key = a < b ? ((long) a << 32) | b : ((long) b << 32) | a;
                    Integer at = crossings.get(key);
                    if (at == null) {
                        int lo = Math.min(a, b), hi = Math.max(a, b);
                        double share = crossing(lo, hi);
                        if (Double.isNaN(share)) {
                            share = 0.5; // rounding missed the loop at a corner of it; the middle is as good
                        }
                        double[] q = new double[3];
                        for (int c = 0; c < 3; c++) {
                            q[c] = p[3 * lo + c] + share * (p[3 * hi + c] - p[3 * lo + c]);
                        }
                        added.add(q);
                        addedColor.add(color == null ? 0 : blend(color[lo], color[hi], share));
                        at = vertices + added.size() - 1;
                        crossings.put(key, at);
                    }
                    polygon[corners++] = at;
                }
            }
            if (corners == 3) {
                out[m++] = polygon[0];
                out[m++] = polygon[1];
                out[m++] = polygon[2];
            } else {
                int s = length(polygon[0], polygon[2], added) <= length(polygon[1], polygon[3], added) ? 0 : 1;
                out[m++] = polygon[s];
                out[m++] = polygon[s + 1];
                out[m++] = polygon[s + 2];
                out[m++] = polygon[s];
                out[m++] = polygon[s + 2];
                out[m++] = polygon[(s + 3) % 4];
            }
        }
        spacing = taken / Math.max(1, takenEdges);
        int n = vertices + added.size();
        p = Arrays.copyOf(p, 3 * n);
        if (color != null) {
            color = Arrays.copyOf(color, n);
        }
        for (int i = 0; i < added.size(); i++) {
            System.arraycopy(added.get(i), 0, p, 3 * (vertices + i), 3);
            if (color != null) {
                color[vertices + i] = addedColor.get(i);
            }
        }
        vertices = n;
        triangles = Arrays.copyOf(out, m);
        compact();
    }

    private double length(int a, int b, List<double[]> added) {
        double[] pa = position(a, added), pb = position(b, added);
        return Math.sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) + (pa[2] - pb[2]) * (pa[2] - pb[2]));
    }

    private double[] position(int v, List<double[]> added) {
        return v < vertices ? new double[] {p[3 * v], p[3 * v + 1], p[3 * v + 2]} : added.get(v - vertices);
    }

    /** Drops the vertices no kept triangle uses, renumbering the triangles in place. */
    private void compact() {
        int[] renumber = new int[vertices];
        Arrays.fill(renumber, -1);
        int[] old = new int[vertices];
        int n = 0;
        for (int i = 0; i < triangles.length; i++) {
            int v = triangles[i];
            if (renumber[v] < 0) {
                renumber[v] = n;
                old[n++] = v;
            }
            triangles[i] = renumber[v];
        }
        double[] np = new double[3 * n];
        int[] nc = color == null ? null : new int[n];
        for (int i = 0; i < n; i++) {
            System.arraycopy(p, 3 * old[i], np, 3 * i, 3);
            if (nc != null) {
                nc[i] = color[old[i]];
            }
        }
        p = np;
        color = nc;
        vertices = n;
    }

    /** The one loop of open edges, in the kept triangles' direction. */
    private void findRim() {
        Map<Long, Integer> directed = new HashMap<>();
        for (int c = 0; c < triangles.length; c++) {
            directed.put(key(triangles[c], triangles[next(c)]), c);
        }
        int[] after = new int[vertices];
        Arrays.fill(after, -1);
        int open = 0, first = -1;
        for (int c = 0; c < triangles.length; c++) {
            int a = triangles[c], b = triangles[next(c)];
            if (!directed.containsKey(key(b, a))) {
                if (after[a] >= 0) {
                    throw new InvalidExtrusionException("the base loop's rim touches itself at one point of the surface; "
                            + "move the base loop a little");
                }
                after[a] = b;
                open++;
                first = first < 0 ? a : first;
            }
        }
        if (open == 0) {
            throw new IllegalStateException("the hole has no rim");
        }
        List<Integer> ring = new ArrayList<>();
        int v = first;
        do {
            ring.add(v);
            v = after[v];
            if (v < 0 || ring.size() > open) {
                throw new IllegalStateException("the hole's rim does not close");
            }
        } while (v != first);
        if (ring.size() != open) {
            throw new InvalidExtrusionException("the base loop opens the figure's " + sheet()
                    + " surface in more than one place; draw it where the surface is one sheet under it");
        }
        rim = ring.stream().mapToInt(Integer::intValue).toArray();
    }

    /** The mean length of the figure's edges. */
    private double meanEdge() {
        int[] t = figure.triangles();
        double sum = 0;
        for (int c = 0; c < t.length; c++) {
            int a = t[c], b = t[next(c)];
            sum += Math.sqrt(Math.pow(figure.x(a) - figure.x(b), 2) + Math.pow(figure.y(a) - figure.y(b), 2)
                    + Math.pow(figure.z(a) - figure.z(b), 2));
        }
        return sum / t.length;
    }

    private static int next(int corner) {
        return corner - corner % 3 + (corner % 3 + 1) % 3;
    }

    private static long key(int a, int b) {
        return ((long) a << 32) | (b & 0xffffffffL);
    }

    /** The colour a share of the way from a to b, channel by channel. */
    static int blend(int a, int b, double share) {
        int out = 0;
        for (int shift = 16; shift >= 0; shift -= 8) {
            int ca = a >> shift & 0xff, cb = b >> shift & 0xff;
            out |= (int) Math.round(ca + share * (cb - ca)) << shift;
        }
        return out;
    }
}
