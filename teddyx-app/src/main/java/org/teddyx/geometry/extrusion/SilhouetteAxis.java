package org.teddyx.geometry.extrusion;

import java.util.Arrays;
import java.util.Locale;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.predicates.Segments;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The silhouette's skeleton and widths (Teddy, Section 5.3: the extruding stroke seen from the
 * side, the base ring seen edge-on as the segment between the stroke's ends). The stroke runs
 * from one end of the base out to its tip, the point farthest from the middle of its ends, and
 * back to the other end; the two sides are paired at equal shares of their lengths, and each
 * pair is one ring of the sweep: its middle a point of the axis, its length the width there, its
 * direction the ring's turn. For the tube-like strokes extrusion is drawn with, this pairing is
 * the chordal axis of the stroke closed by the base, and it never branches.
 */
final class SilhouetteAxis {
    /** How far from the base loop, as a share of its size, the silhouette may start and end. */
    static final double NEAR = 0.25;
    /** How many of the stroke's points are tried as its tip, and at how many pairs each. */
    static final int TIP_CANDIDATES = 400;
    static final int TIP_PAIRS = 64;
    /** The shortest side a tip may leave, as a share of the other. */
    static final double SIDE_SHARE = 0.3;

    /** The pairs: left[j] on the stroke's first side, right[j] on its second, j = 0 at the base. */
    final double[] lx;
    final double[] ly;
    final double[] rx;
    final double[] ry;
    /** The tip. */
    final double tipX;
    final double tipY;

    private SilhouetteAxis(double[] lx, double[] ly, double[] rx, double[] ry, double tipX, double tipY) {
        this.lx = lx;
        this.ly = ly;
        this.rx = rx;
        this.ry = ry;
        this.tipX = tipX;
        this.tipY = tipY;
    }

    /**
     * The axis of the silhouette (xs, ys) over the base {@code loop}, in pairs at about {@code step} apart.
     *
     * @throws InvalidExtrusionException when the silhouette does not start and end at the base,
     * does not reach out of it, or crosses itself (closed across its ends)
     */
    static SilhouetteAxis of(double[] xs, double[] ys, BaseLoop loop, double step) {
        Stroke line;
        try {
            StrokeValidator.requireUsable(Stroke.of(xs, ys, null));
            line = Stroke.of(xs, ys, null).withoutRepeats();
        } catch (InvalidStrokeException e) {
            throw new InvalidExtrusionException("the silhouette " + e.getMessage().replaceFirst("^invalid stroke: ", "is unusable: "));
        }
        int n = line.size();
        if (n < 3) {
            throw new InvalidExtrusionException("the silhouette needs three distinct points (its two ends at the base and a tip), it has " + n);
        }
        double[] x = line.xs(), y = line.ys();
        double size = loop.diameter();
        for (int end : new int[] {0, n - 1}) {
            double d = loop.distance(x[end], y[end]);
            if (d > NEAR * size) {
                throw new InvalidExtrusionException(String.format(Locale.ROOT,
                        "the silhouette must start and end at the base loop: its %s point (%.6g, %.6g) is %.3g from it (at most %.3g)",
                        end == 0 ? "first" : "last", x[end], y[end], d, NEAR * size));
            }
        }
        double chord = Math.hypot(x[n - 1] - x[0], y[n - 1] - y[0]);
        if (chord < 0.1 * size) {
            throw new InvalidExtrusionException(String.format(Locale.ROOT,
                    "the silhouette's ends are %.3g apart; they must span the base loop (at least %.3g), as the base seen from the side",
                    chord, 0.1 * size));
        }
        try {
            StrokeValidator.validate(line);
        } catch (InvalidStrokeException e) {
            throw new InvalidExtrusionException("the silhouette, closed across its ends, "
                    + e.getMessage().replaceFirst("^invalid stroke: (it )?", ""));
        }
        double mx = 0.5 * (x[0] + x[n - 1]), my = 0.5 * (y[0] + y[n - 1]);
        double reach = 0;
        for (int i = 1; i < n - 1; i++) {
            reach = Math.max(reach, Math.hypot(x[i] - mx, y[i] - my));
        }
        if (reach < 0.1 * chord) {
            throw new InvalidExtrusionException("the silhouette does not reach out of the base; draw it out and back");
        }
        int tip = tip(x, y);
        double[][] left = side(x, y, 0, tip), right = side(x, y, n - 1, tip);
        int pairs = (int) Math.min(2_000, Math.max(3, Math.ceil(Math.max(length(left), length(right)) / step)));
        double[][] l = resample(left, pairs), r = resample(right, pairs);
        return new SilhouetteAxis(l[0], l[1], r[0], r[1], x[tip], y[tip]);
    }

    /**
     * The tip: the point that splits the stroke into the two sides that pair best, those whose
     * pairs are shortest in all (a tip placed wrongly pairs points across the part, not around
     * it). Where the stroke turns, the farthest point from the base is not its tip; this is.
     * At most {@link #TIP_CANDIDATES} points, evenly spread, are tried, each splitting the stroke
     * into sides no shorter than {@link #SIDE_SHARE} of each other: on a stroke wider than it is
     * tall (a shallow bump, a cavity's profile) a point by one end would pair every point of the
     * stroke with that end, a fan shorter in all than the pairs across.
     */
    private static int tip(double[] x, double[] y) {
        int n = x.length, stride = Math.max(1, (n - 2) / TIP_CANDIDATES);
        double[] along = new double[n];
        for (int i = 1; i < n; i++) {
            along[i] = along[i - 1] + Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        }
        double total = along[n - 1];
        // The best balanced tip, or (a stroke of a few long segments may have none) the best of all.
        int best = -1, bestAny = 1;
        double bestCost = Double.POSITIVE_INFINITY, bestAnyCost = Double.POSITIVE_INFINITY;
        for (int i = 1; i < n - 1; i += stride) {
            double[][] l = resample(side(x, y, 0, i), TIP_PAIRS), r = resample(side(x, y, n - 1, i), TIP_PAIRS);
            double cost = 0;
            for (int j = 0; j < TIP_PAIRS; j++) {
                cost += Math.hypot(r[0][j] - l[0][j], r[1][j] - l[1][j]);
            }
            if (cost < bestAnyCost) {
                bestAnyCost = cost;
                bestAny = i;
            }
            double first = along[i], second = total - along[i];
            if (Math.min(first, second) >= SIDE_SHARE * Math.max(first, second) && cost < bestCost) {
                bestCost = cost;
                best = i;
            }
        }
        return best >= 0 ? best : bestAny;
    }

    /** The stroke from point {@code from} to point {@code tip}, in that order. */
    private static double[][] side(double[] x, double[] y, int from, int tip) {
        if (from <= tip) {
            return new double[][] {Arrays.copyOfRange(x, from, tip + 1), Arrays.copyOfRange(y, from, tip + 1)};
        }
        return new double[][] {reversed(Arrays.copyOfRange(x, tip, from + 1)), reversed(Arrays.copyOfRange(y, tip, from + 1))};
    }

    /** The number of pairs, the last at the tip. */
    int pairs() {
        return lx.length;
    }

    double midX(int j) {
        return 0.5 * (lx[j] + rx[j]);
    }

    double midY(int j) {
        return 0.5 * (ly[j] + ry[j]);
    }

    double width(int j) {
        return Math.hypot(rx[j] - lx[j], ry[j] - ly[j]);
    }

    /**
     * Refuses an axis whose rings, each its pair's segment widened by {@code widen} about its
     * middle, cross one another among the first {@code last + 1}: the swept part would pass
     * through itself where the silhouette bends more sharply than its width.
     */
    void requireUnfolded(double widen, int last) {
        double[] ax = new double[last + 1], ay = new double[last + 1], bx = new double[last + 1], by = new double[last + 1];
        for (int j = 0; j <= last; j++) {
            double hx = 0.5 * widen * (rx[j] - lx[j]), hy = 0.5 * widen * (ry[j] - ly[j]);
            ax[j] = midX(j) - hx;
            ay[j] = midY(j) - hy;
            bx[j] = midX(j) + hx;
            by[j] = midY(j) + hy;
        }
        int turn = 0;
        for (int j = 0; j < last; j++) {
            int o1 = Predicates.orient2d(ax[j], ay[j], bx[j], by[j], bx[j + 1], by[j + 1]);
            int o2 = Predicates.orient2d(ax[j], ay[j], bx[j + 1], by[j + 1], ax[j + 1], ay[j + 1]);
            turn = turn == 0 ? o1 : turn;
            if (o1 != turn || o2 != turn) {
                throw folded(j);
            }
        }
        for (int i = 0; i <= last; i++) {
            for (int j = i + 2; j <= last; j++) {
                if (Segments.intersect(ax[i], ay[i], bx[i], by[i], ax[j], ay[j], bx[j], by[j])) {
                    throw folded(i);
                }
            }
        }
    }

    private InvalidExtrusionException folded(int j) {
        return new InvalidExtrusionException(String.format(Locale.ROOT,
                "the silhouette bends more sharply than its width near (%.6g, %.6g); the swept part would pass through itself there",
                midX(j), midY(j)));
    }

    private static double length(double[][] line) {
        double s = 0;
        for (int i = 1; i < line[0].length; i++) {
            s += Math.hypot(line[0][i] - line[0][i - 1], line[1][i] - line[1][i - 1]);
        }
        return s;
    }

    /** {@code count} points at equal shares of the polyline's length, its ends included. */
    private static double[][] resample(double[][] line, int count) {
        double[] x = line[0], y = line[1];
        double[] along = new double[x.length];
        for (int i = 1; i < x.length; i++) {
            along[i] = along[i - 1] + Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        }
        double total = along[x.length - 1];
        double[] ox = new double[count], oy = new double[count];
        int seg = 0;
        for (int j = 0; j < count; j++) {
            double u = total * j / (count - 1);
            while (seg + 2 < x.length && along[seg + 1] < u) {
                seg++;
            }
            double len = along[seg + 1] - along[seg];
            double s = len > 0 ? Math.min(1, Math.max(0, (u - along[seg]) / len)) : 0;
            ox[j] = x[seg] + s * (x[seg + 1] - x[seg]);
            oy[j] = y[seg] + s * (y[seg + 1] - y[seg]);
        }
        ox[count - 1] = x[x.length - 1];
        oy[count - 1] = y[y.length - 1];
        return new double[][] {ox, oy};
    }

    private static double[] reversed(double[] a) {
        double[] out = new double[a.length];
        for (int i = 0; i < a.length; i++) {
            out[i] = a[a.length - 1 - i];
        }
        return out;
    }
}
