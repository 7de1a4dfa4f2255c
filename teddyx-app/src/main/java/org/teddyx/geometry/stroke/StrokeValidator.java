package org.teddyx.geometry.stroke;

import java.util.Optional;

/**
 * Decides whether a stroke bounds a simple polygon (thesis Section II: "the program then first
 * analyzes whether or not the stroke intersects itself"). The checks, in order: finite
 * coordinates, at least three distinct points, a non-zero area, and no self-intersection
 * ({@link SelfIntersections}, O(n log n)). Repeated consecutive points are dropped first.
 */
public final class StrokeValidator {
    private StrokeValidator() {}

    /**
     * The stroke without repeated consecutive points, when it is valid.
     *
     * @throws InvalidStrokeException naming the first problem found and where it is
     */
    public static Stroke validate(Stroke stroke) {
        requireFinite(stroke);
        Stroke loop = stroke.withoutRepeats();
        if (loop.size() < 3) {
            throw new InvalidStrokeException("invalid stroke: it has " + loop.size()
                    + " distinct point" + (loop.size() == 1 ? "" : "s") + ", a closed stroke needs at least 3");
        }
        if (isCollinear(loop)) {
            throw new InvalidStrokeException("invalid stroke: it has zero area (all " + loop.size()
                    + " points lie on one line through " + loop.describePoint(0) + ")");
        }
        Optional<SelfIntersections.Contact> contact = SelfIntersections.find(loop.xs(), loop.ys());
        if (contact.isPresent()) {
            throw new InvalidStrokeException("invalid stroke: it crosses itself: " + describe(loop, contact.get()));
        }
        return loop;
    }

    /**
     * @throws InvalidStrokeException naming the first point with a NaN or infinite coordinate
     */
    public static void requireFinite(Stroke stroke) {
        for (int i = 0; i < stroke.size(); i++) {
            if (!Double.isFinite(stroke.x(i)) || !Double.isFinite(stroke.y(i))) {
                throw new InvalidStrokeException("invalid stroke: " + stroke.describePoint(i)
                        + " has a coordinate that is not a finite number");
            }
        }
    }

    /** True when the stroke, without repeats, bounds a simple polygon. */
    public static boolean isValid(Stroke stroke) {
        try {
            validate(stroke);
            return true;
        } catch (InvalidStrokeException e) {
            return false;
        }
    }

    static String describe(Stroke loop, SelfIntersections.Contact c) {
        return loop.describeSegment(c.first()) + " meets " + loop.describeSegment(c.second());
    }

    /** True when every point lies on the line through point 0 and the first point apart from it. */
    private static boolean isCollinear(Stroke s) {
        for (int k = 2; k < s.size(); k++) {
            if (org.teddyx.geometry.predicates.Predicates.orient2d(s.x(0), s.y(0), s.x(1), s.y(1), s.x(k), s.y(k)) != 0) {
                return false;
            }
        }
        return true;
    }
}
