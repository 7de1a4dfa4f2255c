package org.teddyx.geometry.predicates;

/** Segment tests built on {@link Predicates#orient2d}: exact, with every degenerate case decided. */
public final class Segments {
    private Segments() {}

    /** True when the closed segments ab and cd share at least one point. */
    public static boolean intersect(double ax, double ay, double bx, double by,
            double cx, double cy, double dx, double dy) {
        int o1 = Predicates.orient2d(ax, ay, bx, by, cx, cy);
        int o2 = Predicates.orient2d(ax, ay, bx, by, dx, dy);
        int o3 = Predicates.orient2d(cx, cy, dx, dy, ax, ay);
        int o4 = Predicates.orient2d(cx, cy, dx, dy, bx, by);
        if (o1 * o2 < 0 && o3 * o4 < 0) {
            return true;
        }
        // Otherwise they can only meet at an endpoint lying on the other segment.
        if (o1 == 0 && within(ax, ay, bx, by, cx, cy)) {
            return true;
        }
        if (o2 == 0 && within(ax, ay, bx, by, dx, dy)) {
            return true;
        }
        if (o3 == 0 && within(cx, cy, dx, dy, ax, ay)) {
            return true;
        }
        return o4 == 0 && within(cx, cy, dx, dy, bx, by);
    }

    /** True when the open segments ab and cd cross at a single point interior to both. */
    public static boolean crossProperly(double ax, double ay, double bx, double by,
            double cx, double cy, double dx, double dy) {
        int o1 = Predicates.orient2d(ax, ay, bx, by, cx, cy);
        int o2 = Predicates.orient2d(ax, ay, bx, by, dx, dy);
        int o3 = Predicates.orient2d(cx, cy, dx, dy, ax, ay);
        int o4 = Predicates.orient2d(cx, cy, dx, dy, bx, by);
        return o1 * o2 < 0 && o3 * o4 < 0;
    }

    /** For p collinear with ab: true when p lies on the closed segment ab (exact comparisons). */
    public static boolean within(double ax, double ay, double bx, double by, double px, double py) {
        return Math.min(ax, bx) <= px && px <= Math.max(ax, bx)
                && Math.min(ay, by) <= py && py <= Math.max(ay, by);
    }
}
