package org.teddyx.geometry.smoothing;

import java.util.Arrays;

/**
 * One curve of the chordal axis between two of its break points (junction or terminal points):
 * the indices of its chordal points in order along the axis. A closed curve (an axis loop with
 * no break point, as around a hole) repeats no point; its last point joins its first.
 */
public record AxisCurve(int[] points, boolean closed) {
    public AxisCurve {
        if (points.length < 2) {
            throw new IllegalArgumentException("an axis curve needs at least 2 points, got " + points.length);
        }
        points = points.clone();
    }

    @Override
    public int[] points() {
        return points.clone();
    }

    public int size() {
        return points.length;
    }

    /** The {@code i}-th point's index. */
    public int point(int i) {
        return points[i];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof AxisCurve c && closed == c.closed && Arrays.equals(points, c.points);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(points) + Boolean.hashCode(closed);
    }

    @Override
    public String toString() {
        return "AxisCurve" + Arrays.toString(points) + (closed ? " closed" : "");
    }
}
