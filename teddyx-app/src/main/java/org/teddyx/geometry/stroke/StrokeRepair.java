package org.teddyx.geometry.stroke;

import java.util.Optional;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.predicates.Segments;

/**
 * Repairs what real pen strokes do and the thesis rejects (beyond the thesis): the end of the
 * stroke overshoots its start, and sharp corners leave tiny loops. Both are self-intersections
 * that cut the loop into two loops, one of them enclosing a negligible area. The repair finds a
 * contact ({@link SelfIntersections}), splits the loop there into the two loops that meet at the
 * contact point, and keeps the larger one when the other encloses at most
 * {@link #DEFAULT_NEGLIGIBLE_AREA} of their total area, until the loop is simple. A genuine
 * self-crossing shape, a figure eight whose lobes are both substantial, is still rejected.
 */
public final class StrokeRepair {
    /** A loop enclosing at most this fraction of the stroke's area is cut off. */
    public static final double DEFAULT_NEGLIGIBLE_AREA = 0.05;

    private StrokeRepair() {}

    /** Repairs with {@link #DEFAULT_NEGLIGIBLE_AREA}. */
    public static Stroke repair(Stroke stroke) {
        return repair(stroke, DEFAULT_NEGLIGIBLE_AREA);
    }

    /**
     * The stroke with its seam overshoot trimmed and its tiny loops cut, without repeated points.
     * A stroke that needs no repair comes back unchanged (apart from repeats). Coordinates must
     * be finite.
     *
     * @throws InvalidStrokeException when a crossing splits the stroke into two substantial loops
     */
    public static Stroke repair(Stroke stroke, double negligibleArea) {
        Stroke loop = stroke.withoutRepeats();
        // Every cut removes at least one point, so this many rounds always suffice.
        for (int round = stroke.size(); round >= 0 && loop.size() >= 3; round--) {
            Optional<SelfIntersections.Contact> contact = SelfIntersections.find(loop.xs(), loop.ys());
            if (contact.isEmpty()) {
                return loop;
            }
            loop = cut(loop, contact.get(), negligibleArea).withoutRepeats();
        }
        return loop;
    }

    /** Splits the loop at the contact of segments i &lt; j and keeps the larger of the two loops. */
    private static Stroke cut(Stroke loop, SelfIntersections.Contact c, double negligibleArea) {
        int n = loop.size();
        int i = c.first(), j = c.second();
        double[] p = contactPoint(loop, i, j);
        // Inner loop: the contact point, then points i+1 .. j. Outer loop: the contact point,
        // then points j+1 .. n-1, 0 .. i.
        int innerCount = j - i;
        int outerCount = n - innerCount;
        double[] ix = new double[innerCount + 1], iy = new double[innerCount + 1];
        int[] il = new int[innerCount + 1];
        double[] ox = new double[outerCount + 1], oy = new double[outerCount + 1];
        int[] ol = new int[outerCount + 1];
        ix[0] = p[0];
        iy[0] = p[1];
        ox[0] = p[0];
        oy[0] = p[1];
        for (int k = 0; k < innerCount; k++) {
            int v = i + 1 + k;
            ix[k + 1] = loop.x(v);
            iy[k + 1] = loop.y(v);
            il[k + 1] = loop.line(v);
        }
        for (int k = 0; k < outerCount; k++) {
            int v = (j + 1 + k) % n;
            ox[k + 1] = loop.x(v);
            oy[k + 1] = loop.y(v);
            ol[k + 1] = loop.line(v);
        }
        Stroke inner = Stroke.of(ix, iy, il);
        Stroke outer = Stroke.of(ox, oy, ol);
        double innerArea = Math.abs(inner.doubleSignedArea());
        double outerArea = Math.abs(outer.doubleSignedArea());
        double total = innerArea + outerArea;
        if (Math.min(innerArea, outerArea) > negligibleArea * total) {
            throw new InvalidStrokeException("invalid stroke: it crosses itself: "
                    + StrokeValidator.describe(loop, c) + ", and both loops it makes are too large to cut off ("
                    + percent(innerArea, total) + " and " + percent(outerArea, total) + " of the area)",
                    StrokeValidator.meetingPoint(loop, c));
        }
        return innerArea > outerArea ? inner : outer;
    }

    private static String percent(double part, double total) {
        return String.format(java.util.Locale.ROOT, "%.1f%%", 100 * part / total);
    }

    /** A point both segments contain: their crossing, or a shared endpoint when they touch or overlap. */
    private static double[] contactPoint(Stroke s, int i, int j) {
        int n = s.size();
        int a = i, b = (i + 1) % n, c = j, d = (j + 1) % n;
        // An endpoint lying on the other segment is exact; prefer it.
        int[][] candidates = {{b, c, d}, {c, a, b}, {a, c, d}, {d, a, b}};
        for (int[] k : candidates) {
            int v = k[0], s0 = k[1], s1 = k[2];
            if (Predicates.orient2d(s.x(s0), s.y(s0), s.x(s1), s.y(s1), s.x(v), s.y(v)) == 0
                    && Segments.within(s.x(s0), s.y(s0), s.x(s1), s.y(s1), s.x(v), s.y(v))) {
                return new double[] {s.x(v), s.y(v)};
            }
        }
        // A proper crossing: solve a + t (b - a) = c + u (d - c).
        double rx = s.x(b) - s.x(a), ry = s.y(b) - s.y(a);
        double qx = s.x(d) - s.x(c), qy = s.y(d) - s.y(c);
        double denom = rx * qy - ry * qx;
        double t = ((s.x(c) - s.x(a)) * qy - (s.y(c) - s.y(a)) * qx) / denom;
        t = Math.max(0, Math.min(1, t));
        return new double[] {s.x(a) + t * rx, s.y(a) + t * ry};
    }
}
