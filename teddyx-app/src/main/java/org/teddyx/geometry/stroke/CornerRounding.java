package org.teddyx.geometry.stroke;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.Point2;

/**
 * A stroke with its sharp corners rounded, as SmoothTeddy and Monster Mash round them before
 * inflating: at a sharp corner the figure closes to a point, where its two halves meet at an
 * edge whose faces fold through far more than a smooth surface's neighbours do, however fine
 * the mesh. A corner is where the stroke turns by more than {@link #SHARP_TURN} over a short
 * run (a pen's corner is spread over a few points); the run around it is replaced by a circular
 * arc tangent to the run's two ends' directions, whose distance from the corner is at most
 * {@code deviation}. Nothing else of the stroke moves, and a rounding that would make the stroke
 * cross itself is not made.
 */
public final class CornerRounding {
    /** A corner turns by more than this (radians): its angle is under 120 degrees. */
    static final double SHARP_TURN = Math.toRadians(60);
    /** Half a corner's angle below which the run doubles back on itself and is no corner to round. */
    private static final double MIN_HALF_ANGLE = Math.toRadians(5);
    /** Points of the arc per radian it turns through. */
    private static final double ARC_POINTS_PER_RADIAN = 8;

    private CornerRounding() {}

    /**
     * {@code stroke} (closed, simple) with every sharp corner rounded by at most
     * {@code deviation}; the stroke itself when none is sharp or the deviation is not positive.
     * {@code window} is the run, in length along the stroke on each side, over which a corner's
     * turn is measured.
     */
    public static Stroke rounded(Stroke stroke, double deviation, double window) {
        return rounded(stroke, deviation, window, 0);
    }

    /**
     * The same, leaving every corner whose arc would be narrower than {@code minRadius}: a needle
     * of a stroke rounded by the deviation keeps a stub about as thin as the needle was, which no
     * mesh of the figure's edge length follows (a closing overshoot's spike folded by 97-107
     * degrees rounded, 44-49 left as drawn, where the remesher takes it in along the rim).
     */
    public static Stroke rounded(Stroke stroke, double deviation, double window, double minRadius) {
        int n = stroke.size();
        if (!(deviation > 0) || !(window > 0) || n < 4) {
            return stroke;
        }
        double[] x = stroke.xs(), y = stroke.ys();
        double[] along = new double[n + 1];
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            along[i + 1] = along[i] + Math.hypot(x[j] - x[i], y[j] - y[i]);
        }
        double perimeter = along[n];
        if (!(window < perimeter / 8)) {
            return stroke;
        }
        double[] turn = new double[n];
        for (int i = 0; i < n; i++) {
            turn[i] = turning(x, y, along, perimeter, i, window);
        }
        // Corners: the sharpest point within a window. Each gets an arc over [s0, s0 + span) of
        // the stroke's length, kept only if it overlaps no arc taken before.
        List<double[]> arcs = new ArrayList<>();
        List<double[]> spans = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double t = Math.abs(turn[i]);
            if (!(t > SHARP_TURN) || !sharpestNear(turn, along, perimeter, i, window)) {
                continue;
            }
            // The corner's edges' directions, from the points a window before and after.
            double[] before = pointAt(x, y, along, perimeter, along[i] - window);
            double[] after = pointAt(x, y, along, perimeter, along[i] + window);
            double inX = x[i] - before[0], inY = y[i] - before[1], outX = after[0] - x[i], outY = after[1] - y[i];
            double inLen = Math.hypot(inX, inY), outLen = Math.hypot(outX, outY);
            if (!(inLen > 0 && outLen > 0)) {
                continue;
            }
            inX /= inLen;
            inY /= inLen;
            outX /= outLen;
            outY /= outLen;
            double turned = Math.atan2(inX * outY - inY * outX, inX * outX + inY * outY);
            double half = (Math.PI - Math.abs(turned)) / 2; // half the corner's angle
            if (half < MIN_HALF_ANGLE) {
                continue; // a U-turn within the window: a thin limb's end, already round at the stroke's scale
            }
            // The circle tangent to both edges whose middle lies `deviation` inside the apex touches
            // them this far from it; a wide corner's is held to the window measured.
            if (deviation * Math.sin(half) / (1 - Math.sin(half)) < minRadius) {
                continue;
            }
            double tangent = Math.min(window, deviation * Math.cos(half) / (1 - Math.sin(half)));
            // The curve leaves the stroke where it is, a tangent's length before and after the apex,
            // along the stroke's own directions there: a pen's corner is cut by a short edge or two, so
            // the apex point and the window's directions are only near the corner's. The curve is
            // the cubic that draws a circular arc between two such ends; shortened until it lies
            // within the deviation of the stroke.
            double[] arc = null;
            double s0 = 0, span = 0;
            for (int attempt = 0; attempt < 6 && arc == null; attempt++, tangent *= 0.8) {
                s0 = ((along[i] - tangent) % perimeter + perimeter) % perimeter;
                span = 2 * tangent;
                arc = curve(x, y, along, perimeter, s0, span, window, deviation);
            }
            if (arc == null) {
                continue;
            }
            boolean overlaps = false;
            for (double[] other : spans) {
                overlaps |= ahead(other[0], s0, perimeter) < other[1] || ahead(s0, other[0], perimeter) < span;
            }
            if (overlaps) {
                continue;
            }
            arcs.add(arc);
            spans.add(new double[] {s0, span});
        }
        if (arcs.isEmpty()) {
            return stroke;
        }
        // The stroke's points outside every arc's span, and the arcs at their spans' starts, in order along it.
        List<double[]> items = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            boolean inside = false;
            for (double[] sp : spans) {
                double a = ahead(sp[0], along[i], perimeter);
                inside |= a > 0 && a < sp[1];
            }
            if (!inside) {
                items.add(new double[] {along[i], 0, i});
            }
        }
        for (int k = 0; k < arcs.size(); k++) {
            items.add(new double[] {spans.get(k)[0], 1, k});
        }
        items.sort((p, q) -> p[0] != q[0] ? Double.compare(p[0], q[0]) : Double.compare(p[1], q[1]));
        List<Point2> out = new ArrayList<>();
        for (double[] item : items) {
            if (item[1] == 0) {
                add(out, stroke.point((int) item[2]));
            } else {
                double[] arc = arcs.get((int) item[2]);
                for (int k = 0; k < arc.length; k += 2) {
                    add(out, new Point2(arc[k], arc[k + 1]));
                }
            }
        }
        if (out.size() > 1 && out.get(0).equals(out.get(out.size() - 1))) {
            out.remove(out.size() - 1);
        }
        Stroke candidate = Stroke.of(out);
        return StrokeValidator.isValid(candidate) ? candidate : stroke;
    }

    private static void add(List<Point2> out, Point2 p) {
        if (out.isEmpty() || !out.get(out.size() - 1).equals(p)) {
            out.add(p);
        }
    }

    /** How far along the stroke b lies ahead of a, in [0, perimeter). */
    private static double ahead(double a, double b, double perimeter) {
        double d = (b - a) % perimeter;
        return d < 0 ? d + perimeter : d;
    }

    /**
     * The curve from the stroke's point at arc length s0 to the one at s0 + span, tangent there to
     * the stroke's directions over half a window before and after, as a cubic that draws the
     * circular arc between them; null when it would stray further than {@code deviation} from the
     * stroke or the ends' directions do not turn the same way as the corner.
     */
    private static double[] curve(double[] x, double[] y, double[] along, double perimeter, double s0, double span,
            double window, double deviation) {
        double[] a = pointAt(x, y, along, perimeter, s0), b = pointAt(x, y, along, perimeter, s0 + span);
        double[] a0 = pointAt(x, y, along, perimeter, s0 - window / 2), b1 = pointAt(x, y, along, perimeter, s0 + span + window / 2);
        double inX = a[0] - a0[0], inY = a[1] - a0[1], outX = b1[0] - b[0], outY = b1[1] - b[1];
        double inLen = Math.hypot(inX, inY), outLen = Math.hypot(outX, outY), chord = Math.hypot(b[0] - a[0], b[1] - a[1]);
        if (!(inLen > 0 && outLen > 0 && chord > 0)) {
            return null;
        }
        inX /= inLen;
        inY /= inLen;
        outX /= outLen;
        outY /= outLen;
        double turned = Math.abs(Math.atan2(inX * outY - inY * outX, inX * outX + inY * outY));
        // For an arc turning through phi over a chord c: radius c / (2 sin(phi / 2)), handles (4/3) tan(phi / 4) radius.
        double handle = turned > 1e-9 ? 4.0 / 3 * Math.tan(turned / 4) * chord / (2 * Math.sin(turned / 2)) : chord / 3;
        double p1x = a[0] + inX * handle, p1y = a[1] + inY * handle, p2x = b[0] - outX * handle, p2y = b[1] - outY * handle;
        int pieces = Math.max(2, (int) Math.ceil(turned * ARC_POINTS_PER_RADIAN));
        double[] out = new double[2 * (pieces + 1)];
        for (int k = 0; k <= pieces; k++) {
            double t = k / (double) pieces, u = 1 - t;
            double px = u * u * u * a[0] + 3 * u * u * t * p1x + 3 * u * t * t * p2x + t * t * t * b[0];
            double py = u * u * u * a[1] + 3 * u * u * t * p1y + 3 * u * t * t * p2y + t * t * t * b[1];
            if (distanceToRun(x, y, along, perimeter, s0, span, px, py) > deviation) {
                return null;
            }
            out[2 * k] = px;
            out[2 * k + 1] = py;
        }
        return out;
    }

    /** The distance from (px, py) to the stroke's run from arc length s0 over span. */
    private static double distanceToRun(double[] x, double[] y, double[] along, double perimeter, double s0, double span,
            double px, double py) {
        int n = x.length;
        int first = indexAt(along, perimeter, s0), last = indexAt(along, perimeter, s0 + span);
        double best = Double.POSITIVE_INFINITY;
        for (int i = first; ; i = (i + 1) % n) {
            int j = (i + 1) % n;
            double dx = x[j] - x[i], dy = y[j] - y[i], len2 = dx * dx + dy * dy;
            double t = len2 > 0 ? Math.max(0, Math.min(1, ((px - x[i]) * dx + (py - y[i]) * dy) / len2)) : 0;
            best = Math.min(best, Math.hypot(x[i] + t * dx - px, y[i] + t * dy - py));
            if (i == last) {
                return best;
            }
        }
    }

    /**
     * Whether point i turns more than every other point within a window along the stroke of it
     * (on a tie, more than those after it and as much as those before): the apex of its corner.
     */
    private static boolean sharpestNear(double[] turn, double[] along, double perimeter, int i, double window) {
        int n = turn.length;
        double t = Math.abs(turn[i]);
        for (int k = (i + 1) % n; k != i && gap(along, perimeter, i, k) < window; k = (k + 1) % n) {
            if (Math.abs(turn[k]) >= t) {
                return false;
            }
        }
        for (int k = (i + n - 1) % n; k != i && gap(along, perimeter, k, i) < window; k = (k + n - 1) % n) {
            if (Math.abs(turn[k]) > t) {
                return false;
            }
        }
        return true;
    }

    /** The length along the stroke from point a forwards to point b. */
    private static double gap(double[] along, double perimeter, int a, int b) {
        double d = along[b] - along[a];
        return d >= 0 ? d : d + perimeter;
    }

    /** The stroke's turn (signed, radians) from a window before point i to a window after it. */
    private static double turning(double[] x, double[] y, double[] along, double perimeter, int i, double window) {
        double[] before = pointAt(x, y, along, perimeter, along[i] - window);
        double[] after = pointAt(x, y, along, perimeter, along[i] + window);
        double inX = x[i] - before[0], inY = y[i] - before[1], outX = after[0] - x[i], outY = after[1] - y[i];
        return Math.atan2(inX * outY - inY * outX, inX * outX + inY * outY);
    }

    /** The point at arc length s along the closed stroke (taken modulo its perimeter). */
    private static double[] pointAt(double[] x, double[] y, double[] along, double perimeter, double s) {
        int n = x.length;
        s = ((s % perimeter) + perimeter) % perimeter;
        int i = indexAt(along, perimeter, s);
        int j = (i + 1) % n;
        double len = along[i + 1] - along[i];
        double t = len > 0 ? (s - along[i]) / len : 0;
        return new double[] {x[i] + t * (x[j] - x[i]), y[i] + t * (y[j] - y[i])};
    }

    /** The point that starts the edge at arc length s (modulo the perimeter). */
    private static int indexAt(double[] along, double perimeter, double s) {
        int n = along.length - 1;
        s = ((s % perimeter) + perimeter) % perimeter;
        int lo = 0, hi = n - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (along[mid] <= s) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }
}
