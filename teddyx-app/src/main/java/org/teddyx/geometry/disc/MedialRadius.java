package org.teddyx.geometry.disc;

import org.teddyx.geometry.stroke.Stroke;

/**
 * The medial radius along a closed polygon: at each of its points the radius of the largest disc
 * inside the polygon that touches it there, and for a point inside, its distance to the polygon
 * and that radius at the polygon's nearest point to it.
 *
 * <p>Each point's disc is found by the shrinking-ball iteration (Ma, Bae, Choi and Jiang 2012):
 * start with a disc of the polygon's size on the inward normal; while another of the polygon's points
 * lies inside it, shrink to the disc through both that touches there. The polygon's points must be
 * dense (the even domain's rim is cut to its spacing) for its edges to keep out of the disc too.
 * Near a sharp convex corner the disc is small, so the figure keeps a tip there; along a sleeve it
 * is the sleeve's half width; for a circle it is the circle.
 */
final class MedialRadius {
    /** Enough rounds for the radius to settle to a relative 1e-12; each round only shrinks it. */
    private static final int MAX_ROUNDS = 64;
    /**
     * The pieces the domain cut a stroke edge into for it to count as straight as drawn: cut in
     * two, it is only as long as the spacing, the stroke's sampling of a curve; in three or more
     * it is a straight run, such as a rectangle's side, that the discs must keep out of.
     */
    private static final int LONG_EDGE_PIECES = 3;

    private final int n;
    private final double[] x;
    private final double[] y;
    private final double[] radius;
    /** Whether each point is one of the stroke's own, not one the even domain put on a long edge. */
    private final boolean[] own;
    /** For each point, the stroke edge it lies on or starts: the index of the own point that starts it. */
    private final int[] edgeStart;
    /** The polygon's edges bucketed for {@link #nearest}. */
    private final NearestEdges edges;

    private MedialRadius(double[] x, double[] y, boolean[] own) {
        this.n = x.length;
        this.x = x;
        this.y = y;
        this.own = own;
        this.radius = new double[n];
        this.edgeStart = new int[n];
        this.edges = new NearestEdges(x, y);
        int start = 0;
        for (int i = 0; i < n; i++) {
            start = own[i] ? i : start;
            edgeStart[i] = start;
        }
    }

    /** The medial radius of {@code polygon}, counter-clockwise or clockwise, at each of its points, all its own. */
    static MedialRadius of(Stroke polygon) {
        boolean[] own = new boolean[polygon.size()];
        java.util.Arrays.fill(own, true);
        return of(polygon, own);
    }

    /**
     * The medial radius of {@code polygon}, whose points are the stroke's own where {@code own} says
     * so and otherwise put on a stroke edge by the even domain (the first point must be the
     * stroke's own). The stroke's points sample a smooth outline, so the discs are tested against
     * them; a point put on a chord lies inside that outline (a circle's chord midpoints lie
     * inside the circle), so the discs are tested against the chord as a segment instead, only
     * where the stroke has such long edges, which are straight as drawn.
     */
    static MedialRadius of(Stroke polygon, boolean[] own) {
        int n = polygon.size();
        if (own.length != n || !own[0]) {
            throw new IllegalArgumentException("the first of the " + n + " points must be the stroke's own");
        }
        double[] x = new double[n], y = new double[n];
        double twice = 0;
        for (int i = 0; i < n; i++) {
            x[i] = polygon.x(i);
            y[i] = polygon.y(i);
        }
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            twice += x[i] * y[j] - x[j] * y[i];
        }
        MedialRadius r = new MedialRadius(x, y, own.clone());
        r.shrinkBalls(twice > 0 ? 1 : -1);
        return r;
    }

    /** The radius at polygon point {@code i}. */
    double radius(int i) {
        return radius[i];
    }

    private void shrinkBalls(double inward) {
        double minX = Double.POSITIVE_INFINITY, maxX = Double.NEGATIVE_INFINITY, minY = minX, maxY = maxX;
        for (int i = 0; i < n; i++) {
            minX = Math.min(minX, x[i]);
            maxX = Math.max(maxX, x[i]);
            minY = Math.min(minY, y[i]);
            maxY = Math.max(maxY, y[i]);
        }
        double start = Math.hypot(maxX - minX, maxY - minY);
        for (int i = 0; i < n; i++) {
            int before = (i + n - 1) % n, after = (i + 1) % n;
            // The inward normal at a point: towards the centre of the circle through it and its two
            // neighbours (exact for points on a circle however unevenly spaced, where the mean of the
            // edges' normals tilts and the disc would shrink to pass between two neighbours), or
            // where the three are in line, the edges' common normal.
            double ax = x[before] - x[i], ay = y[before] - y[i], bx = x[after] - x[i], by = y[after] - y[i];
            double cross = ax * by - ay * bx, a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
            // The chord from one neighbour to the other, and its inward normal (the left one for a
            // counter-clockwise polygon).
            double inX = -(by - ay) * inward, inY = (bx - ax) * inward;
            double nx = inX, ny = inY;
            if (Math.abs(cross) > 1e-9 * Math.sqrt(a2 * b2)) {
                // The circumcentre relative to point i, turned inward: at a reflex corner it lies outside.
                nx = (by * a2 - ay * b2) / (2 * cross);
                ny = (ax * b2 - bx * a2) / (2 * cross);
                if (nx * inX + ny * inY < 0) {
                    nx = -nx;
                    ny = -ny;
                }
            }
            double len = Math.hypot(nx, ny);
            if (!(len > 0)) {
                // A needle's tip, its edges doubling back: no disc fits.
                continue;
            }
            nx /= len;
            ny /= len;
            double r = start;
            for (int round = 0; round < MAX_ROUNDS; round++) {
                double cx = x[i] + r * nx, cy = y[i] + r * ny;
                double[] q = nearestIntruder(i, cx, cy);
                if (Math.hypot(q[0] - cx, q[1] - cy) >= r * (1 - 1e-12)) {
                    break;
                }
                double qx = q[0] - x[i], qy = q[1] - y[i];
                double along = qx * nx + qy * ny;
                double shrunk = (qx * qx + qy * qy) / (2 * along);
                if (!(shrunk < r)) {
                    break;
                }
                r = shrunk;
            }
            radius[i] = r;
        }
    }

    /**
     * What nearest (px, py) a disc touching point {@code self} must keep out: the stroke's own
     * points other than {@code self}, and the long stroke edges (those the domain cut into {@link #LONG_EDGE_PIECES} or more)
     * other than the ones {@code self} lies on. Not the short edges: at a corner the two edges
     * leave the point into any disc touching there, however small, while their far ends lie on it
     * when the corner is a circle's.
     */
    private double[] nearestIntruder(int self, double px, double py) {
        double best = Double.POSITIVE_INFINITY, bx = Double.NaN, by = Double.NaN;
        int ownEdge = edgeStart[self], before = own[self] ? edgeStart[(self + n - 1) % n] : -1;
        for (int k = 0; k < n; k++) {
            if (!own[k]) {
                continue;
            }
            int next = k + 1;
            while (next < n && !own[next]) {
                next++;
            }
            if (k != self) {
                double dx = x[k] - px, dy = y[k] - py, d2 = dx * dx + dy * dy;
                if (d2 < best) {
                    best = d2;
                    bx = x[k];
                    by = y[k];
                }
            }
            if (next - k >= LONG_EDGE_PIECES && k != ownEdge && k != before) {
                int j = next % n;
                double ex = x[j] - x[k], ey = y[j] - y[k], len2 = ex * ex + ey * ey;
                double t = len2 > 0 ? ((px - x[k]) * ex + (py - y[k]) * ey) / len2 : 0;
                t = t < 0 ? 0 : t > 1 ? 1 : t;
                double qx = x[k] + t * ex, qy = y[k] + t * ey, dx = qx - px, dy = qy - py, d2 = dx * dx + dy * dy;
                if (d2 < best) {
                    best = d2;
                    bx = qx;
                    by = qy;
                }
            }
        }
        return new double[] {bx, by};
    }

    /** Writes the distance from (px, py) to the polygon and the nearest point's x and y into {@code out}. */
    private int nearest(double px, double py, double[] out) {
        double[] best = new double[1];
        int edge = edges.nearest(px, py, this::squaredDistance, best);
        int j = edge + 1 == n ? 0 : edge + 1;
        double ex = x[j] - x[edge], ey = y[j] - y[edge], len2 = ex * ex + ey * ey;
        double bestT = len2 > 0 ? ((px - x[edge]) * ex + (py - y[edge]) * ey) / len2 : 0;
        bestT = bestT < 0 ? 0 : bestT > 1 ? 1 : bestT;
        out[0] = Math.sqrt(best[0]);
        out[1] = x[edge] + bestT * (x[j] - x[edge]);
        out[2] = y[edge] + bestT * (y[j] - y[edge]);
        return edge;
    }

    /** The squared distance from (px, py) to edge i. */
    private double squaredDistance(int i, double px, double py) {
        int j = i + 1 == n ? 0 : i + 1;
        double ex = x[j] - x[i], ey = y[j] - y[i], len2 = ex * ex + ey * ey;
        double t = len2 > 0 ? ((px - x[i]) * ex + (py - y[i]) * ey) / len2 : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double dx = x[i] + t * ex - px, dy = y[i] + t * ey - py;
        return dx * dx + dy * dy;
    }

    /**
     * Writes into {@code out} the distance from inside point (px, py) to the polygon and the medial
     * radius at the polygon's nearest point, taken along the nearest edge between its two ends'.
     */
    void at(double px, double py, double[] out) {
        double[] near = new double[3];
        int edge = nearest(px, py, near);
        int j = edge + 1 == n ? 0 : edge + 1;
        double ex = x[j] - x[edge], ey = y[j] - y[edge], len2 = ex * ex + ey * ey;
        double t = len2 > 0 ? ((near[1] - x[edge]) * ex + (near[2] - y[edge]) * ey) / len2 : 0;
        out[0] = near[0];
        out[1] = radius[edge] + t * (radius[j] - radius[edge]);
    }
}
