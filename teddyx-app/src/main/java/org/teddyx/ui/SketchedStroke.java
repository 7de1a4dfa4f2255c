package org.teddyx.ui;

import java.util.Arrays;

/**
 * The points the mouse recorded on the sketchpad for one stroke, in drawing order, in the pad's
 * pixels (x right, y down, as the thesis's determinant test assumes). The stroke is closed
 * implicitly: the last point joins the first. Filtering (the thesis's minimum spacing) is the
 * pipeline's job; the pad only drops repeats of the same pixel.
 */
public record SketchedStroke(double[] xy) {
    public SketchedStroke {
        if (xy.length % 2 != 0) {
            throw new IllegalArgumentException("stroke coordinates come in x, y pairs; got " + xy.length + " numbers");
        }
        for (int i = 0; i < xy.length; i++) {
            if (!Double.isFinite(xy[i])) {
                throw new IllegalArgumentException("stroke point " + (i / 2) + " has a non-finite coordinate " + xy[i]);
            }
        }
        xy = xy.clone();
    }

    @Override
    public double[] xy() {
        return xy.clone();
    }

    public int pointCount() {
        return xy.length / 2;
    }

    public double x(int i) {
        return xy[2 * i];
    }

    public double y(int i) {
        return xy[2 * i + 1];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SketchedStroke s && Arrays.equals(xy, s.xy);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(xy);
    }

    @Override
    public String toString() {
        return "SketchedStroke[" + pointCount() + " points]";
    }
}
