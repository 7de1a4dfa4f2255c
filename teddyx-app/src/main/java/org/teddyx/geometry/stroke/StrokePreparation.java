package org.teddyx.geometry.stroke;

import org.teddyx.io.InputLimits;

/**
 * From the points a pen or a file gave to the polygon the triangulation takes, the same way for
 * every caller (the sketchpad, the command line): reject non-finite or huge coordinates and too many points, filter successive
 * points to the minimum distance (thesis Section II), repair pen artefacts unless told not to
 * (seam overshoot, tiny corner loops), and validate.
 */
public final class StrokePreparation {
    private StrokePreparation() {}

    /**
     * @param minDistance the filter's minimum spacing; negative for the default (relative to the
     *        stroke's size); 0 keeps every distinct point (a polygon file used as given)
     * @throws InvalidStrokeException naming the first problem and where it is
     */
    public static Stroke prepare(Stroke raw, double minDistance, boolean repair) {
        StrokeValidator.requireUsable(raw);
        Stroke filtered = minDistance < 0 ? StrokeFilter.filter(raw) : StrokeFilter.filter(raw, minDistance);
        if (filtered.size() > InputLimits.MAX_FIGURE_POINTS) {
            throw new InvalidStrokeException("invalid stroke: " + filtered.size() + " of its " + raw.size()
                    + " points remain after the filter, more than the " + InputLimits.MAX_FIGURE_POINTS
                    + " a figure is made from (a larger minimum distance, or the default, thins it)");
        }
        Stroke repaired = repair ? StrokeRepair.repair(filtered) : filtered;
        return StrokeValidator.validate(repaired);
    }
}
