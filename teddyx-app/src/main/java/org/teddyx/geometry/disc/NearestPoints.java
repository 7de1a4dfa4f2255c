package org.teddyx.geometry.disc;

/**
 * Points of the plane, to find the nearest to a query in about constant time ({@link PlaneBuckets},
 * about one point to a bucket). Ties go to the lowest index, as a scan in index order gives them.
 */
final class NearestPoints {
    private final double[] x, y;
    private final PlaneBuckets buckets;

    /** The points (x[i], y[i]), at least one, finite. */
    NearestPoints(double[] x, double[] y) {
        if (x.length == 0) {
            throw new IllegalArgumentException("need at least one point");
        }
        this.x = x.clone();
        this.y = y.clone();
        // About one point to a bucket where they are spread evenly, and never more buckets than points.
        double cell = PlaneBuckets.cellFor(x, y, x.length);
        double[] px = this.x, py = this.y;
        this.buckets = new PlaneBuckets(x.length, (i, out) -> {
            out[0] = out[2] = px[i];
            out[1] = out[3] = py[i];
        }, cell, x.length);
    }

    /** The index of the point nearest (px, py). */
    int nearest(double px, double py) {
        return buckets.nearest(px, py, i -> (x[i] - px) * (x[i] - px) + (y[i] - py) * (y[i] - py));
    }
}
