package org.teddyx.geometry.predicates;

/**
 * The robust geometric predicates every stage of the 2D pipeline decides with. Each first
 * evaluates in floating point and returns at once when the result exceeds Shewchuk's proven
 * forward error bound (Shewchuk 1997, Section 4: {@code ccwerrboundA}, {@code iccerrboundA});
 * otherwise Shewchuk's stage B decides from the rounded differences ({@link AdaptiveStages}),
 * and failing that it recomputes exactly with floating-point expansions ({@link Expansion}). The answer
 * is therefore always the sign of the exact determinant of the given doubles: no epsilon, no
 * tolerance, and no algorithm built on these ever sees an inconsistent answer.
 *
 * <p>Signs are those of the usual mathematical determinants in the coordinates as given. In the
 * sketchpad's y-down coordinates a positive {@link #orient2d} is a clockwise turn on screen.
 * Coordinates must stay well inside the double range (no overflow or underflow of products).
 */
public final class Predicates {
    /** Half an ulp of 1: the unit roundoff of IEEE double arithmetic. */
    private static final double EPSILON = 0x1p-53;
    private static final double CCW_ERROR_BOUND = (3 + 16 * EPSILON) * EPSILON;
    private static final double INCIRCLE_ERROR_BOUND = (10 + 96 * EPSILON) * EPSILON;

    private Predicates() {}

    /**
     * The sign of det [[ax, ay, 1], [bx, by, 1], [cx, cy, 1]]: +1 when a, b, c make a
     * counter-clockwise turn (x right, y up), -1 clockwise, 0 when they are collinear.
     */
    public static int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
        double detLeft = (ax - cx) * (by - cy);
        double detRight = (ay - cy) * (bx - cx);
        double det = detLeft - detRight;
        double detSum;
        if (detLeft > 0) {
            if (detRight <= 0) {
                return sign(det);
            }
            detSum = detLeft + detRight;
        } else if (detLeft < 0) {
            if (detRight >= 0) {
                return sign(det);
            }
            detSum = -detLeft - detRight;
        } else {
            return sign(det);
        }
        double bound = CCW_ERROR_BOUND * detSum;
        if (det >= bound || -det >= bound) {
            return sign(det);
        }
        int staged = AdaptiveStages.orient2d(ax, ay, bx, by, cx, cy);
        return staged != AdaptiveStages.UNDECIDED ? staged : exactOrient2d(ax, ay, bx, by, cx, cy);
    }

    /**
     * The in-circle test: +1 when d lies strictly inside the circle through a, b, c (given
     * counter-clockwise), -1 when strictly outside, 0 when the four points are cocircular.
     * With a, b, c clockwise the sign is reversed.
     */
    public static int incircle(double ax, double ay, double bx, double by, double cx, double cy,
            double dx, double dy) {
        double adx = ax - dx, ady = ay - dy;
        double bdx = bx - dx, bdy = by - dy;
        double cdx = cx - dx, cdy = cy - dy;
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double alift = adx * adx + ady * ady;
        double blift = bdx * bdx + bdy * bdy;
        double clift = cdx * cdx + cdy * cdy;
        double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
        double permanent = (Math.abs(bdxcdy) + Math.abs(cdxbdy)) * alift
                + (Math.abs(cdxady) + Math.abs(adxcdy)) * blift
                + (Math.abs(adxbdy) + Math.abs(bdxady)) * clift;
        double bound = INCIRCLE_ERROR_BOUND * permanent;
        if (det > bound || -det > bound) {
            return sign(det);
        }
        int staged = AdaptiveStages.incircle(ax, ay, bx, by, cx, cy, dx, dy, permanent);
        return staged != AdaptiveStages.UNDECIDED ? staged : exactIncircle(ax, ay, bx, by, cx, cy, dx, dy);
    }

    /**
     * Thales' test for the circle with diameter ab: +1 when p lies strictly inside it, 0 on it,
     * -1 outside. It is the sign of -(p - a) . (p - b); the pruning of the chordal axis asks it.
     */
    public static int inDiametralCircle(double ax, double ay, double bx, double by, double px, double py) {
        double t1 = (px - ax) * (px - bx);
        double t2 = (py - ay) * (py - by);
        double dot = t1 + t2;
        // Same shape as orient2d (a sum of two products of rounded differences): same bound.
        double bound = CCW_ERROR_BOUND * (Math.abs(t1) + Math.abs(t2));
        if (dot > bound || -dot > bound) {
            return -sign(dot);
        }
        double[] exact = Expansion.add(Expansion.mul(Expansion.diff(px, ax), Expansion.diff(px, bx)),
                Expansion.mul(Expansion.diff(py, ay), Expansion.diff(py, by)));
        return -Expansion.sign(exact);
    }

    static int exactOrient2d(double ax, double ay, double bx, double by, double cx, double cy) {
        double[] left = Expansion.mul(Expansion.diff(ax, cx), Expansion.diff(by, cy));
        double[] right = Expansion.mul(Expansion.diff(ay, cy), Expansion.diff(bx, cx));
        return Expansion.sign(Expansion.sub(left, right));
    }

    static int exactIncircle(double ax, double ay, double bx, double by, double cx, double cy,
            double dx, double dy) {
        double[] adx = Expansion.diff(ax, dx), ady = Expansion.diff(ay, dy);
        double[] bdx = Expansion.diff(bx, dx), bdy = Expansion.diff(by, dy);
        double[] cdx = Expansion.diff(cx, dx), cdy = Expansion.diff(cy, dy);
        double[] alift = Expansion.add(Expansion.mul(adx, adx), Expansion.mul(ady, ady));
        double[] blift = Expansion.add(Expansion.mul(bdx, bdx), Expansion.mul(bdy, bdy));
        double[] clift = Expansion.add(Expansion.mul(cdx, cdx), Expansion.mul(cdy, cdy));
        double[] bc = Expansion.sub(Expansion.mul(bdx, cdy), Expansion.mul(cdx, bdy));
        double[] ca = Expansion.sub(Expansion.mul(cdx, ady), Expansion.mul(adx, cdy));
        double[] ab = Expansion.sub(Expansion.mul(adx, bdy), Expansion.mul(bdx, ady));
        double[] det = Expansion.add(Expansion.add(Expansion.mul(alift, bc), Expansion.mul(blift, ca)),
                Expansion.mul(clift, ab));
        return Expansion.sign(det);
    }

    private static int sign(double v) {
        return v > 0 ? 1 : v < 0 ? -1 : 0;
    }
}
