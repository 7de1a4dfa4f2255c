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

    /**
     * The stroke moved and scaled uniformly so that it is centred in a {@code width} x
     * {@code height} pad with {@code margin} (a fraction of the smaller side) left on every side:
     * a sample drawn at another size fits the pad it is shown on.
     */
    public SketchedStroke fittedTo(double width, double height, double margin) {
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < pointCount(); i++) {
            minX = Math.min(minX, x(i));
            maxX = Math.max(maxX, x(i));
            minY = Math.min(minY, y(i));
            maxY = Math.max(maxY, y(i));
        }
        double pad = margin * Math.min(width, height);
        double scale = Math.min((width - 2 * pad) / Math.max(maxX - minX, 1e-300), (height - 2 * pad) / Math.max(maxY - minY, 1e-300));
        double cx = (minX + maxX) / 2, cy = (minY + maxY) / 2;
        double[] out = new double[xy.length];
        for (int i = 0; i < pointCount(); i++) {
            out[2 * i] = width / 2 + (x(i) - cx) * scale;
            out[2 * i + 1] = height / 2 + (y(i) - cy) * scale;
        }
        return new SketchedStroke(out);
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
