package org.teddyx.geometry.disc;

import org.teddyx.geometry.inflation.Elevation;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.PlanarFigure;

/**
 * How much lower the thesis's elevation measure raises each chordal point than Teddy's (thesis
 * Section II): the average length of all the edges at the point over the average length of those
 * to the stroke. The thesis's measure mixes in the short edges along the axis, so the ratio is
 * below 1 in the sleeves; it jumps from one chordal point to the next with the way the CDT cut the
 * sleeve (the thesis's humps), which is why the disc inflation smooths it before it scales anything.
 * It is held at most 1, Teddy's own proportions.
 */
final class MeasureRatio {
    private final double[] ratio;
    private final NearestPoints points;

    private MeasureRatio(double[] x, double[] y, double[] ratio) {
        this.ratio = ratio;
        this.points = x.length == 0 ? null : new NearestPoints(x, y);
    }

    /** The ratio at each chordal point of {@code figure}. */
    static MeasureRatio of(PlanarFigure figure) {
        double[] thesis = Elevation.heights(figure, ElevationMode.THESIS, 1);
        double[] teddy = Elevation.heights(figure, ElevationMode.TEDDY, 1);
        int k = 0;
        for (int p = 0; p < figure.pointCount(); p++) {
            k += figure.isChordal(p) ? 1 : 0;
        }
        double[] x = new double[k], y = new double[k], ratio = new double[k];
        k = 0;
        for (int p = 0; p < figure.pointCount(); p++) {
            if (figure.isChordal(p)) {
                x[k] = figure.x(p);
                y[k] = figure.y(p);
                // Never above 1: next to a terminal fan that reaches into a small bump of the stroke,
                // the thesis's long edge to the junction gave up to 2.9 times Teddy's measure, and
                // even smoothed that stood as a spike on the figure.
                ratio[k++] = Math.min(1, thesis[p] / teddy[p]);
            }
        }
        return new MeasureRatio(x, y, ratio);
    }

    /**
     * The ratio at the chordal point nearest (px, py): a field over the inside, constant on each
     * point's cell (ties to the first point, as a scan in order gives them).
     */
    double nearest(double px, double py) {
        return points == null ? 1 : ratio[points.nearest(px, py)];
    }
}
