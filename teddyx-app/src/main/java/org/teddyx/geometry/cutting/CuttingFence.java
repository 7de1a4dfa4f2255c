package org.teddyx.geometry.cutting;

import java.util.Locale;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.io.InputLimits;

/**
 * Teddy's cutting stroke (Igarashi et al. 1999, Section 4.3) as a surface: an open polyline in the
 * figure's x-y plane, the figure seen along its z axis, standing as a vertical fence. Its two ends
 * are carried on along their last segments far beyond the figure, so that the fence crosses the
 * figure from side to side however short the stroke was drawn, and divides the plane in two:
 * the right of the stroke's direction (x to the right, y up) and its left.
 *
 * <p>A point's side is decided exactly: the fence and a wide arc around its right side bound a
 * polygon, and the point is on the right when it lies inside it (the crossing rule with the exact
 * orientation test), on the fence when it lies on one of its segments.
 */
final class CuttingFence {
    /** How far past the figure the ends are carried, in diagonals of the figure and stroke's box. */
    private static final double REACH = 10;
    /** The radius of the closing arc, in the same diagonals: well outside the carried-on ends. */
    private static final double ARC = 100;
    /** The closing arc's step (radians). */
    private static final double ARC_STEP = Math.toRadians(5);

    private final double[] x;
    private final double[] y;
    /** The length of the fence from its first point to each point. */
    private final double[] along;
    /** The closed polygon of the right side: the fence, then the arc back to its start. */
    private final double[] px;
    private final double[] py;

    private CuttingFence(double[] x, double[] y, double[] px, double[] py) {
        this.x = x;
        this.y = y;
        this.px = px;
        this.py = py;
        along = new double[x.length];
        for (int i = 1; i < x.length; i++) {
            along[i] = along[i - 1] + Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        }
    }

    /**
     * The fence of a stroke across a figure whose x-y box is {@code bounds} (min x, min y, max x,
     * max y).
     *
     * @throws InvalidCutException when the stroke has fewer than two distinct points, a
     * coordinate that is not finite or out of range, or crosses itself (its carried-on ends included)
     */
    static CuttingFence of(double[] xs, double[] ys, double[] bounds) {
        if (xs.length != ys.length) {
            throw new IllegalArgumentException("x and y differ in length");
        }
        int n = 0;
        double[] sx = new double[xs.length], sy = new double[xs.length];
        for (int i = 0; i < xs.length; i++) {
            if (!Double.isFinite(xs[i]) || !Double.isFinite(ys[i])) {
                throw new InvalidCutException(String.format(Locale.ROOT, "the cutting stroke's point %d is not a finite number (%s, %s)",
                        i + 1, xs[i], ys[i]));
            }
            if (Math.abs(xs[i]) > InputLimits.MAX_COORDINATE || Math.abs(ys[i]) > InputLimits.MAX_COORDINATE) {
                throw new InvalidCutException(String.format(Locale.ROOT, "the cutting stroke's point %d (%s, %s) has a coordinate outside %s,"
                        + " the range accepted", i + 1, xs[i], ys[i], InputLimits.COORDINATE_RANGE));
            }
            if (n > 0 && xs[i] == sx[n - 1] && ys[i] == sy[n - 1]) {
                continue; // a repeated point adds no segment
            }
            sx[n] = xs[i];
            sy[n] = ys[i];
            n++;
        }
        if (n < 2) {
            throw new InvalidCutException("the cutting stroke needs two distinct points, it has " + n);
        }
        double minX = bounds[0], minY = bounds[1], maxX = bounds[2], maxY = bounds[3];
        for (int i = 0; i < n; i++) {
            minX = Math.min(minX, sx[i]);
            maxX = Math.max(maxX, sx[i]);
            minY = Math.min(minY, sy[i]);
            maxY = Math.max(maxY, sy[i]);
        }
        double diagonal = Math.max(Math.hypot(maxX - minX, maxY - minY), Double.MIN_NORMAL);
        double cx = 0.5 * (minX + maxX), cy = 0.5 * (minY + maxY);
        // The fence: the stroke with a point carried on before its first and after its last.
        double[] fx = new double[n + 2], fy = new double[n + 2];
        System.arraycopy(sx, 0, fx, 1, n);
        System.arraycopy(sy, 0, fy, 1, n);
        double[] start = carried(sx[0], sy[0], sx[1], sy[1], REACH * diagonal);
        double[] end = carried(sx[n - 1], sy[n - 1], sx[n - 2], sy[n - 2], REACH * diagonal);
        fx[0] = start[0];
        fy[0] = start[1];
        fx[n + 1] = end[0];
        fy[n + 1] = end[1];
        requireSimple(fx, fy);
        // Back from the end to the start clockwise about the centre, out at the arc's radius: the
        // fence and this path bound the right side. Everything the fence passes near lies within
        // the reach, far inside the arc, so the path crosses nothing of the fence.
        double radius = ARC * diagonal;
        double aEnd = Math.atan2(fy[n + 1] - cy, fx[n + 1] - cx), aStart = Math.atan2(fy[0] - cy, fx[0] - cx);
        double sweep = aEnd - aStart;
        while (sweep <= 0) {
            sweep += 2 * Math.PI;
        }
        int steps = (int) Math.ceil(sweep / ARC_STEP);
        double[] px = new double[n + 2 + steps + 1], py = new double[px.length];
        System.arraycopy(fx, 0, px, 0, n + 2);
        System.arraycopy(fy, 0, py, 0, n + 2);
        for (int k = 0; k <= steps; k++) {
            double a = aEnd - sweep * k / steps;
            px[n + 2 + k] = cx + radius * Math.cos(a);
            py[n + 2 + k] = cy + radius * Math.sin(a);
        }
        return new CuttingFence(fx, fy, px, py);
    }

    /** The point at {@code reach} from (ax, ay) away from (bx, by). */
    private static double[] carried(double ax, double ay, double bx, double by, double reach) {
        double dx = ax - bx, dy = ay - by, length = Math.hypot(dx, dy);
        return new double[] {ax + dx / length * reach, ay + dy / length * reach};
    }

    private static void requireSimple(double[] fx, double[] fy) {
        int m = fx.length - 1;
        for (int i = 0; i < m; i++) {
            for (int j = i + 2; j < m; j++) {
                if (segmentsMeet(fx[i], fy[i], fx[i + 1], fy[i + 1], fx[j], fy[j], fx[j + 1], fy[j + 1])) {
                    // Segment numbers of the stroke as drawn (the carried-on ends are 0 and m - 1).
                    throw new InvalidCutException(String.format(Locale.ROOT,
                            "the cutting stroke crosses itself (segment %s and segment %s)", label(i, m), label(j, m)));
                }
            }
        }
    }

    private static String label(int segment, int segments) {
        return segment == 0 ? "before its start" : segment == segments - 1 ? "after its end" : Integer.toString(segment);
    }

    private static boolean segmentsMeet(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
        int o1 = Predicates.orient2d(ax, ay, bx, by, cx, cy), o2 = Predicates.orient2d(ax, ay, bx, by, dx, dy);
        int o3 = Predicates.orient2d(cx, cy, dx, dy, ax, ay), o4 = Predicates.orient2d(cx, cy, dx, dy, bx, by);
        if (o1 * o2 < 0 && o3 * o4 < 0) {
            return true;
        }
        return o1 == 0 && within(cx, cy, ax, ay, bx, by) || o2 == 0 && within(dx, dy, ax, ay, bx, by)
                || o3 == 0 && within(ax, ay, cx, cy, dx, dy) || o4 == 0 && within(bx, by, cx, cy, dx, dy);
    }

    /** Whether p, on the line through a and b, lies on the segment a-b. */
    private static boolean within(double px, double py, double ax, double ay, double bx, double by) {
        return Math.min(ax, bx) <= px && px <= Math.max(ax, bx) && Math.min(ay, by) <= py && py <= Math.max(ay, by);
    }

    /** +1 when (qx, qy) lies to the right of the fence, -1 to its left, 0 on it. */
    int side(double qx, double qy) {
        for (int i = 0; i + 1 < x.length; i++) {
            if (Predicates.orient2d(x[i], y[i], x[i + 1], y[i + 1], qx, qy) == 0 && within(qx, qy, x[i], y[i], x[i + 1], y[i + 1])) {
                return 0;
            }
        }
        boolean inside = false;
        int m = px.length;
        for (int i = 0, j = m - 1; i < m; j = i++) {
            // Edge j -> i; a crossing of the rightward ray from q, half-open in y.
            if ((py[j] <= qy) != (py[i] <= qy)) {
                int o = Predicates.orient2d(px[j], py[j], px[i], py[i], qx, qy);
                if (py[i] > py[j] ? o > 0 : o < 0) {
                    inside = !inside;
                }
            }
        }
        return inside ? 1 : -1;
    }

    /**
     * Where the segment from a to b first meets the fence: its parameter along a-b (0 at a, 1 at
     * b) and the fence's length up to there, or null when it does not meet it.
     */
    double[] crossing(double ax, double ay, double bx, double by) {
        double best = Double.POSITIVE_INFINITY, at = 0;
        double ex = bx - ax, ey = by - ay;
        for (int i = 0; i + 1 < x.length; i++) {
            double fx = x[i + 1] - x[i], fy = y[i + 1] - y[i];
            double denominator = ex * fy - ey * fx;
            if (denominator == 0) {
                continue; // parallel: a point on the fence is met through its neighbouring segments
            }
            double wx = x[i] - ax, wy = y[i] - ay;
            double t = (wx * fy - wy * fx) / denominator;
            double s = (wx * ey - wy * ex) / denominator;
            if (t >= 0 && t <= 1 && s >= 0 && s <= 1 && t < best) {
                best = t;
                at = along[i] + s * (along[i + 1] - along[i]);
            }
        }
        return best <= 1 ? new double[] {best, at} : null;
    }

    /** The fence's length from its first point to the point of the fence nearest (qx, qy). */
    double alongOf(double qx, double qy) {
        double best = Double.POSITIVE_INFINITY, at = 0;
        for (int i = 0; i + 1 < x.length; i++) {
            double fx = x[i + 1] - x[i], fy = y[i + 1] - y[i];
            double s = Math.max(0, Math.min(1, ((qx - x[i]) * fx + (qy - y[i]) * fy) / (fx * fx + fy * fy)));
            double d = Math.hypot(x[i] + s * fx - qx, y[i] + s * fy - qy);
            if (d < best) {
                best = d;
                at = along[i] + s * (along[i + 1] - along[i]);
            }
        }
        return at;
    }

    /** The point of the fence at length {@code u} from its first point, into out[0], out[1]. */
    void pointAt(double u, double[] out) {
        int i = 0;
        while (i + 2 < x.length && along[i + 1] < u) {
            i++;
        }
        double length = along[i + 1] - along[i];
        double s = length > 0 ? (u - along[i]) / length : 0;
        out[0] = x[i] + s * (x[i + 1] - x[i]);
        out[1] = y[i] + s * (y[i + 1] - y[i]);
    }
}
