package org.teddyx.geometry.stroke;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.geometry.Point2;

/**
 * A stroke: the ordered points of a press / drag / release on the sketchpad, closed into a loop
 * (the last point joins the first). Coordinates are the sketchpad's, y downward, from the pad,
 * the stroke files and the samples alike, through every 2D stage; the flat figure alone turns
 * them y up for the 3D figure ({@code FlatFigures}). Segment
 * {@code i} runs from point {@code i} to point {@code i + 1} (modulo the size).
 *
 * <p>A stroke may carry, for each point, the line of the file it was read from, so that an error
 * can say where the user should look; 0 means unknown. A stroke is not necessarily valid:
 * {@link StrokeValidator} says whether it bounds a simple polygon.
 */
public final class Stroke {
    private final double[] xs;
    private final double[] ys;
    private final int[] lines;

    private Stroke(double[] xs, double[] ys, int[] lines) {
        this.xs = xs;
        this.ys = ys;
        this.lines = lines;
    }

    /** A stroke through the given points, in order. */
    public static Stroke of(List<Point2> points) {
        double[] xs = new double[points.size()];
        double[] ys = new double[points.size()];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = points.get(i).x();
            ys[i] = points.get(i).y();
        }
        return new Stroke(xs, ys, new int[xs.length]);
    }

    /** A stroke from flat coordinate arrays (copied) and optional source lines (null: unknown). */
    public static Stroke of(double[] xs, double[] ys, int[] lines) {
        if (xs.length != ys.length || (lines != null && lines.length != xs.length)) {
            throw new IllegalArgumentException("coordinate arrays differ in length: " + xs.length + ", " + ys.length
                    + (lines == null ? "" : ", " + lines.length));
        }
        return new Stroke(xs.clone(), ys.clone(), lines == null ? new int[xs.length] : lines.clone());
    }

    public int size() {
        return xs.length;
    }

    public double x(int i) {
        return xs[i];
    }

    public double y(int i) {
        return ys[i];
    }

    public Point2 point(int i) {
        return new Point2(xs[i], ys[i]);
    }

    /** The file line point {@code i} came from, or 0 when unknown. */
    public int line(int i) {
        return lines[i];
    }

    /** A copy of the x coordinates. */
    public double[] xs() {
        return xs.clone();
    }

    /** A copy of the y coordinates. */
    public double[] ys() {
        return ys.clone();
    }

    public List<Point2> points() {
        List<Point2> out = new ArrayList<>(xs.length);
        for (int i = 0; i < xs.length; i++) {
            out.add(point(i));
        }
        return out;
    }

    /** The same loop without points equal to the point before them (the last compared with the first). */
    public Stroke withoutRepeats() {
        int n = xs.length;
        boolean[] keep = new boolean[n];
        int kept = 0;
        int prev = -1;
        for (int i = 0; i < n; i++) {
            if (prev < 0 || xs[prev] != xs[i] || ys[prev] != ys[i]) {
                keep[i] = true;
                kept++;
                prev = i;
            }
        }
        // The loop closes: trailing points equal to the first are repeats too.
        for (int i = n - 1; i > 0 && kept > 1 && xs[i] == xs[0] && ys[i] == ys[0]; i--) {
            if (keep[i]) {
                keep[i] = false;
                kept--;
            }
        }
        return kept == n ? this : select(keep, kept);
    }

    /** The points whose flag is set, in order. */
    Stroke select(boolean[] keep, int count) {
        double[] nx = new double[count];
        double[] ny = new double[count];
        int[] nl = new int[count];
        int k = 0;
        for (int i = 0; i < keep.length; i++) {
            if (keep[i]) {
                nx[k] = xs[i];
                ny[k] = ys[i];
                nl[k] = lines[i];
                k++;
            }
        }
        return new Stroke(nx, ny, nl);
    }

    /** Twice the signed area (shoelace), positive for a counter-clockwise loop in x-right, y-up terms. */
    public double doubleSignedArea() {
        double sum = 0;
        int n = xs.length;
        for (int i = 0; i < n; i++) {
            int j = i + 1 == n ? 0 : i + 1;
            sum += (xs[i] - xs[0]) * (ys[j] - ys[0]) - (xs[j] - xs[0]) * (ys[i] - ys[0]);
        }
        return sum;
    }

    /** The length of the diagonal of the bounding box: the stroke's size. */
    public double diagonal() {
        if (xs.length == 0) {
            return 0;
        }
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < xs.length; i++) {
            minX = Math.min(minX, xs[i]);
            maxX = Math.max(maxX, xs[i]);
            minY = Math.min(minY, ys[i]);
            maxY = Math.max(maxY, ys[i]);
        }
        return Math.hypot(maxX - minX, maxY - minY);
    }

    /** How an error names point {@code i}: its index, its coordinates and, when known, its file line. */
    public String describePoint(int i) {
        return "point " + i + " (" + xs[i] + ", " + ys[i] + ")" + (lines[i] > 0 ? " at line " + lines[i] : "");
    }

    /** How an error names segment {@code i}, from point i to point i + 1. */
    public String describeSegment(int i) {
        int j = (i + 1) % xs.length;
        return "segment " + i + "-" + j + " (" + xs[i] + ", " + ys[i] + ")-(" + xs[j] + ", " + ys[j] + ")"
                + (lines[i] > 0 ? " at lines " + lines[i] + "-" + lines[j] : "");
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Stroke s && Arrays.equals(xs, s.xs) && Arrays.equals(ys, s.ys);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(xs) + Arrays.hashCode(ys);
    }

    @Override
    public String toString() {
        return "Stroke[" + xs.length + " points]";
    }
}
