package org.teddyx.geometry.extrusion;

import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The base loop in the figure's x-y plane: a simple closed polygon, turned counter-clockwise,
 * with the exact inside test and the crossings of a segment with it that the hole is cut along.
 */
final class BaseLoop {
    private final double[] x;
    private final double[] y;
    private final double minX;
    private final double minY;
    private final double maxX;
    private final double maxY;

    private BaseLoop(double[] x, double[] y) {
        this.x = x;
        this.y = y;
        double ax = Double.POSITIVE_INFINITY, ay = Double.POSITIVE_INFINITY, bx = Double.NEGATIVE_INFINITY, by = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < x.length; i++) {
            ax = Math.min(ax, x[i]);
            ay = Math.min(ay, y[i]);
            bx = Math.max(bx, x[i]);
            by = Math.max(by, y[i]);
        }
        minX = ax;
        minY = ay;
        maxX = bx;
        maxY = by;
    }

    /**
     * The loop through the points (a repeated last point closing it is dropped).
     *
     * @throws InvalidExtrusionException when the points do not bound a simple polygon
     */
    static BaseLoop of(double[] xs, double[] ys) {
        int n = xs.length;
        if (n > 1 && xs[0] == xs[n - 1] && ys[0] == ys[n - 1]) {
            n--; // drawn closed: the last point is the first
        }
        double[] px = java.util.Arrays.copyOf(xs, n), py = java.util.Arrays.copyOf(ys, n);
        Stroke loop;
        try {
            loop = StrokeValidator.validate(Stroke.of(px, py, null));
        } catch (InvalidStrokeException e) {
            throw new InvalidExtrusionException("the base loop is not a simple closed loop: "
                    + e.getMessage().replaceFirst("^invalid stroke: ", ""));
        }
        double[] lx = loop.xs(), ly = loop.ys();
        double area = 0;
        for (int i = 0, j = lx.length - 1; i < lx.length; j = i++) {
            area += (lx[j] - lx[i]) * (ly[j] + ly[i]);
        }
        if (area < 0) {
            reverse(lx);
            reverse(ly);
        }
        return new BaseLoop(lx, ly);
    }

    /**
     * The loop moved out by {@code d}, each point along its two edges' mean outward normal.
     *
     * @throws InvalidExtrusionException when the moved loop crosses itself
     */
    BaseLoop offset(double d) {
        int n = x.length;
        double[] ox = new double[n], oy = new double[n];
        for (int i = 0; i < n; i++) {
            int a = (i + n - 1) % n, b = (i + 1) % n;
            double ax = x[i] - x[a], ay = y[i] - y[a], bx = x[b] - x[i], by = y[b] - y[i];
            double la = Math.hypot(ax, ay), lb = Math.hypot(bx, by);
            double nx = ay / la + by / lb, ny = -ax / la - bx / lb, ln = Math.hypot(nx, ny);
            ox[i] = x[i] + d * nx / ln;
            oy[i] = y[i] + d * ny / ln;
        }
        return of(ox, oy);
    }

    private static void reverse(double[] a) {
        for (int i = 0, j = a.length - 1; i < j; i++, j--) {
            double t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
    }

    int size() {
        return x.length;
    }

    double x(int i) {
        return x[i];
    }

    double y(int i) {
        return y[i];
    }

    /** The diagonal of the loop's box. */
    double diameter() {
        return Math.hypot(maxX - minX, maxY - minY);
    }

    /** +1 when (qx, qy) lies inside the loop, 0 on it, -1 outside; exact. */
    int side(double qx, double qy) {
        if (qx < minX || qx > maxX || qy < minY || qy > maxY) {
            return -1;
        }
        boolean inside = false;
        int n = x.length;
        for (int i = 0, j = n - 1; i < n; j = i++) {
            int o = Predicates.orient2d(x[j], y[j], x[i], y[i], qx, qy);
            if (o == 0 && Math.min(x[i], x[j]) <= qx && qx <= Math.max(x[i], x[j])
                    && Math.min(y[i], y[j]) <= qy && qy <= Math.max(y[i], y[j])) {
                return 0;
            }
            // Edge j -> i; a crossing of the rightward ray from q, half-open in y.
            if ((y[j] <= qy) != (y[i] <= qy) && (y[i] > y[j] ? o > 0 : o < 0)) {
                inside = !inside;
            }
        }
        return inside ? 1 : -1;
    }

    /** Where the segment from a to b first meets the loop, as a share of a-b (0 at a), or NaN. */
    double crossing(double ax, double ay, double bx, double by) {
        double best = Double.NaN;
        double ex = bx - ax, ey = by - ay;
        int n = x.length;
        for (int i = 0; i < n; i++) {
            int k = (i + 1) % n;
            double fx = x[k] - x[i], fy = y[k] - y[i];
            double denominator = ex * fy - ey * fx;
            if (denominator == 0) {
                continue; // parallel: the neighbouring edges are met instead
            }
            double wx = x[i] - ax, wy = y[i] - ay;
            double t = (wx * fy - wy * fx) / denominator, s = (wx * ey - wy * ex) / denominator;
            if (t >= 0 && t <= 1 && s >= 0 && s <= 1 && !(t >= best)) {
                best = t;
            }
        }
        return best;
    }

    /** The distance from (qx, qy) to the loop. */
    double distance(double qx, double qy) {
        double best = Double.POSITIVE_INFINITY;
        int n = x.length;
        for (int i = 0; i < n; i++) {
            int k = (i + 1) % n;
            double fx = x[k] - x[i], fy = y[k] - y[i];
            double s = Math.max(0, Math.min(1, ((qx - x[i]) * fx + (qy - y[i]) * fy) / (fx * fx + fy * fy)));
            best = Math.min(best, Math.hypot(x[i] + s * fx - qx, y[i] + s * fy - qy));
        }
        return best;
    }
}
