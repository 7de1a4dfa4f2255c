package org.teddyx.ui;

import org.teddyx.geometry.stroke.Stroke;

/**
 * The stroke on the sketchpad: a view of the pipeline's {@link Stroke}, which it holds as it is
 * (no copy), with what the pad adds to it (the check that every coordinate is finite, and the
 * fitting of a sample into the pad). The pad's pixels are the stroke's own coordinates (x right,
 * y down, as the thesis's determinant test assumes), so a stroke drawn here goes to the pipeline,
 * to a file and back without changing form; the figure turns y up once, in the flat figure
 * ({@code FlatFigures}). The stroke is closed implicitly: the last point joins the first.
 * Filtering (the thesis's minimum spacing) is the pipeline's job; the pad only drops repeats of
 * the same pixel.
 */
public final class SketchedStroke {
    private final Stroke stroke;

    /** The stroke through the pad's points, x, y pairs in drawing order. */
    public SketchedStroke(double[] xy) {
        this(fromPairs(xy));
    }

    private SketchedStroke(Stroke stroke) {
        for (int i = 0; i < stroke.size(); i++) {
            if (!Double.isFinite(stroke.x(i)) || !Double.isFinite(stroke.y(i))) {
                double bad = Double.isFinite(stroke.x(i)) ? stroke.y(i) : stroke.x(i);
                throw new IllegalArgumentException("stroke point " + i + " has a non-finite coordinate " + bad);
            }
        }
        this.stroke = stroke;
    }

    /** {@code stroke} on the pad, as it is. */
    public static SketchedStroke of(Stroke stroke) {
        return new SketchedStroke(stroke);
    }

    private static Stroke fromPairs(double[] xy) {
        if (xy.length % 2 != 0) {
            throw new IllegalArgumentException("stroke coordinates come in x, y pairs; got " + xy.length + " numbers");
        }
        double[] xs = new double[xy.length / 2], ys = new double[xy.length / 2];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = xy[2 * i];
            ys[i] = xy[2 * i + 1];
        }
        return Stroke.of(xs, ys, null);
    }

    /** The stroke itself, for the pipeline and the stroke files. */
    public Stroke stroke() {
        return stroke;
    }

    /** A copy of the points as x, y pairs. */
    public double[] xy() {
        double[] xy = new double[2 * stroke.size()];
        for (int i = 0; i < stroke.size(); i++) {
            xy[2 * i] = stroke.x(i);
            xy[2 * i + 1] = stroke.y(i);
        }
        return xy;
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
        double[] xs = new double[pointCount()], ys = new double[pointCount()];
        for (int i = 0; i < pointCount(); i++) {
            xs[i] = width / 2 + (x(i) - cx) * scale;
            ys[i] = height / 2 + (y(i) - cy) * scale;
        }
        return new SketchedStroke(Stroke.of(xs, ys, null));
    }

    public int pointCount() {
        return stroke.size();
    }

    public double x(int i) {
        return stroke.x(i);
    }

    public double y(int i) {
        return stroke.y(i);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SketchedStroke s && stroke.equals(s.stroke);
    }

    @Override
    public int hashCode() {
        return stroke.hashCode();
    }

    @Override
    public String toString() {
        return "SketchedStroke[" + pointCount() + " points]";
    }
}
