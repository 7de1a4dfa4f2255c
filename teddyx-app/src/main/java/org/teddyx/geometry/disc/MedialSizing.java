package org.teddyx.geometry.disc;

import org.teddyx.geometry.remesh.SizeField;

/**
 * The edge length a figure raised from the medial radius asks for: a fraction of the radius the
 * surface bends with across it, which is the medial radius (a thin limb's half width, a tip's
 * rounded end), lowered in the thesis's proportions to the rim's sqrt(s) rho. Known at the
 * domain's points; a point of the figure takes its nearest domain point's (the figure's two
 * halves lie over the same domain, so only x and y count).
 */
final class MedialSizing implements SizeField {
    /**
     * Edges per radius: around a half circle of radius rho, edges of rho / 4 turn the faces by
     * about 14 degrees each, under the 15 degrees the figure's dihedral p99 may reach.
     */
    static final double PER_RADIUS = 0.25;

    private final double[] size;
    private final NearestPoints points;

    private MedialSizing(double[] x, double[] y, double[] size) {
        this.size = size;
        this.points = new NearestPoints(x, y);
    }

    /** The sizing over domain points (x[i], y[i]), each asking for {@code size[i]}. */
    static MedialSizing of(double[] x, double[] y, double[] size) {
        return new MedialSizing(x, y, size.clone());
    }

    @Override
    public double at(double px, double py, double pz) {
        return size[points.nearest(px, py)];
    }
}
