package org.teddyx.geometry.stroke;

import org.teddyx.geometry.predicates.Predicates;

/**
 * Which way a stroke runs. Thesis Section II: the determinant about each point p[k],
 * det [[p[k-1], 1], [p[k], 1], [p[k+1], 1]], is positive at the points of a convex polygon traced
 * clockwise in Java's y-down coordinates and negative counter-clockwise; points between collinear
 * edges (determinant 0) take the sign of the point before them, and the majority of signs gives
 * the direction.
 *
 * <p>The vote can be wrong: a simple polygon may have up to n - 3 concave points, so a comb or a
 * spiky star can outvote its convex points. {@link #of} is exact instead: the lowest point in
 * (x, y) order is always convex, so its determinant alone gives the direction. The pipeline uses
 * {@link #of}; {@link #byMajorityVote} is the thesis's rule, kept to show where it fails.
 */
public final class StrokeOrientation {
    private StrokeOrientation() {}

    /**
     * The sign (+1 or -1) of the thesis's determinant about every point, zeros taking the sign of
     * the point before them. The stroke must not have all its points on one line.
     */
    public static int[] determinantSigns(Stroke s) {
        int n = s.size();
        int[] raw = new int[n];
        int firstNonZero = -1;
        for (int k = 0; k < n; k++) {
            raw[k] = determinantSign(s, k);
            if (raw[k] != 0 && firstNonZero < 0) {
                firstNonZero = k;
            }
        }
        if (firstNonZero < 0) {
            throw new InvalidStrokeException("invalid stroke: it has zero area (all " + n + " points on one line)");
        }
        int[] signs = new int[n];
        int carried = raw[firstNonZero];
        for (int step = 0; step < n; step++) {
            int k = (firstNonZero + step) % n;
            if (raw[k] != 0) {
                carried = raw[k];
            }
            signs[k] = carried;
        }
        return signs;
    }

    /** The sign of orient2d(p[k-1], p[k], p[k+1]): the thesis's determinant about point k. */
    public static int determinantSign(Stroke s, int k) {
        int n = s.size();
        int a = (k + n - 1) % n, c = (k + 1) % n;
        return Predicates.orient2d(s.x(a), s.y(a), s.x(k), s.y(k), s.x(c), s.y(c));
    }

    /** The thesis's rule: the majority of the determinant signs (a tie falls back to {@link #of}). */
    public static ScreenOrientation byMajorityVote(Stroke s) {
        int balance = 0;
        for (int sign : determinantSigns(s)) {
            balance += sign;
        }
        if (balance == 0) {
            return of(s);
        }
        return balance > 0 ? ScreenOrientation.CLOCKWISE : ScreenOrientation.COUNTER_CLOCKWISE;
    }

    /** The exact direction of a simple polygon's stroke: the determinant at its lowest (x, y) point. */
    public static ScreenOrientation of(Stroke s) {
        int low = 0;
        for (int k = 1; k < s.size(); k++) {
            if (s.x(k) < s.x(low) || (s.x(k) == s.x(low) && s.y(k) < s.y(low))) {
                low = k;
            }
        }
        int sign = determinantSign(s, low);
        if (sign == 0) {
            throw new InvalidStrokeException("invalid stroke: " + s.describePoint(low)
                    + " is its lowest point but lies between collinear segments, so the stroke is degenerate");
        }
        return sign > 0 ? ScreenOrientation.CLOCKWISE : ScreenOrientation.COUNTER_CLOCKWISE;
    }
}
