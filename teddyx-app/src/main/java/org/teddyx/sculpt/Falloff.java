package org.teddyx.sculpt;

/**
 * How much of a stroke a vertex gets by its distance from the tool's centre: the smooth
 * polynomial kernel (1 - t^2)^2 of t = distance / radius (Wyvill's soft-object falloff). It is 1
 * with zero slope at the centre and 0 with zero slope at the rim, so a dent has no crease at its
 * middle and meets the untouched surface without a kink.
 */
public final class Falloff {
    private Falloff() {}

    /** The weight in [0, 1] of a vertex at squared distance {@code d2} from the centre of a tool of {@code radius}. */
    public static double weight(double d2, double radius) {
        double t2 = d2 / (radius * radius);
        if (!(t2 < 1)) {
            return 0;
        }
        double u = 1 - t2;
        return u * u;
    }
}
