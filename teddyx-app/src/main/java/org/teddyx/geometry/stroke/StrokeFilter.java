package org.teddyx.geometry.stroke;

/**
 * Thesis Section II: "the set of points collected is filtered, so that successive points in the
 * polygon are a minimum distance apart from each other". A point is kept when it lies at least
 * the minimum distance from the last point kept; the first point always stays, and the last one
 * kept must also be that far from the first, since the loop closes there.
 */
public final class StrokeFilter {
    /** The default minimum distance, as a fraction of the stroke's size (its bounding-box diagonal). */
    public static final double DEFAULT_RELATIVE_DISTANCE = 0.015;

    private StrokeFilter() {}

    /** Filters with the default distance: {@link #DEFAULT_RELATIVE_DISTANCE} of the stroke's size. */
    public static Stroke filter(Stroke raw) {
        return filter(raw, DEFAULT_RELATIVE_DISTANCE * raw.diagonal());
    }

    /** Keeps points at least {@code minDistance} apart (0 keeps every distinct point). */
    public static Stroke filter(Stroke raw, double minDistance) {
        if (!(minDistance >= 0) || Double.isInfinite(minDistance)) {
            throw new IllegalArgumentException("minimum distance must be finite and >= 0, got " + minDistance);
        }
        int n = raw.size();
        boolean[] keep = new boolean[n];
        if (n == 0) {
            return raw;
        }
        keep[0] = true;
        int kept = 1;
        int last = 0;
        for (int i = 1; i < n; i++) {
            if (far(raw, last, i, minDistance)) {
                keep[i] = true;
                kept++;
                last = i;
            }
        }
        // Close the loop: drop the last kept points while they crowd the first one.
        while (last > 0 && !far(raw, last, 0, minDistance)) {
            keep[last] = false;
            kept--;
            do {
                last--;
            } while (last > 0 && !keep[last]);
        }
        return raw.select(keep, kept);
    }

    private static boolean far(Stroke s, int a, int b, double minDistance) {
        double dx = s.x(a) - s.x(b), dy = s.y(a) - s.y(b);
        return minDistance == 0 ? dx != 0 || dy != 0 : dx * dx + dy * dy >= minDistance * minDistance;
    }
}
