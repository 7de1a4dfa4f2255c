package org.teddyx.geometry.stroke;

import java.util.Optional;
import org.teddyx.geometry.Point2;
import org.teddyx.io.InputLimits;

/**
 * Decides whether a stroke bounds a simple polygon (thesis Section II: "the program then first
 * analyzes whether or not the stroke intersects itself"). The checks, in order: finite
 * coordinates of bounded magnitude, at least three distinct points, a non-zero area, and no self-intersection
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
        requireUsable(stroke);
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
            throw new InvalidStrokeException("invalid stroke: it crosses itself: " + describe(loop, contact.get()),
                    meetingPoint(loop, contact.get()));
        }
        return loop;
    }

    /**
     * Checks what the pipeline can take at all: at most {@link InputLimits#MAX_STROKE_POINTS}
     * points, each coordinate a finite number of magnitude at most {@link InputLimits#MAX_COORDINATE},
     * and a size neither too small for the figure's tolerances nor too small beside its distance
     * from the origin ({@link InputLimits#extentProblem}).
     *
     * @throws InvalidStrokeException naming the first point out of bounds, with its file line
     */
    public static void requireUsable(Stroke stroke) {
        if (stroke.size() > InputLimits.MAX_STROKE_POINTS) {
            throw new InvalidStrokeException("invalid stroke: it has " + stroke.size() + " points, more than the "
                    + InputLimits.MAX_STROKE_POINTS + " a stroke may have");
        }
        double minX = Double.POSITIVE_INFINITY, minY = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX, distance = 0;
        for (int i = 0; i < stroke.size(); i++) {
            double x = stroke.x(i), y = stroke.y(i);
            if (!Double.isFinite(x) || !Double.isFinite(y)) {
                throw new InvalidStrokeException("invalid stroke: " + stroke.describePoint(i)
                        + " has a coordinate that is not a finite number");
            }
            if (Math.abs(x) > InputLimits.MAX_COORDINATE || Math.abs(y) > InputLimits.MAX_COORDINATE) {
                throw new InvalidStrokeException("invalid stroke: " + stroke.describePoint(i)
                        + " has a coordinate outside " + InputLimits.COORDINATE_RANGE + ", the range accepted");
            }
            minX = Math.min(minX, x);
            maxX = Math.max(maxX, x);
            minY = Math.min(minY, y);
            maxY = Math.max(maxY, y);
            distance = Math.max(distance, Math.max(Math.abs(x), Math.abs(y)));
        }
        String problem = stroke.size() == 0 ? null : InputLimits.extentProblem(Math.max(maxX - minX, maxY - minY), distance);
        if (problem != null) {
            throw new InvalidStrokeException("invalid stroke: " + problem);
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

    /**
     * Where two segments that touch meet, for a drawing program to mark: the intersection of their
     * lines, or for overlapping collinear segments the first end of one lying on the other. Only
     * for display; the decision that they touch was made with exact predicates.
     */
    static Point2 meetingPoint(Stroke loop, SelfIntersections.Contact c) {
        int n = loop.size();
        double ax = loop.x(c.first()), ay = loop.y(c.first());
        double bx = loop.x((c.first() + 1) % n), by = loop.y((c.first() + 1) % n);
        double cx = loop.x(c.second()), cy = loop.y(c.second());
        double dx = loop.x((c.second() + 1) % n), dy = loop.y((c.second() + 1) % n);
        double den = (bx - ax) * (dy - cy) - (by - ay) * (dx - cx);
        if (den != 0) {
            double t = ((cx - ax) * (dy - cy) - (cy - ay) * (dx - cx)) / den;
            t = Math.max(0, Math.min(1, t));
            return new Point2(ax + t * (bx - ax), ay + t * (by - ay));
        }
        return new Point2(cx, cy);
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
