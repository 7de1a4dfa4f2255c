package org.teddyx.geometry.inflation;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The thesis's "humps" finding as numbers (Section II, Illustration 20): the roughness of the
 * chordal heights for elevation factors 1 to 4, without smoothing and with the B-splines.
 */
public final class HumpsTable {
    /** One elevation factor: roughness over the whole axis and along the sleeves, raw and smoothed. */
    public record Row(double factor, double raw, double smoothed, double rawSleeves, double smoothedSleeves) {
        /** The share of the sleeve roughness the smoothing removed. */
        public double removed() {
            return rawSleeves == 0 ? 0 : 1 - smoothedSleeves / rawSleeves;
        }
    }

    private HumpsTable() {}

    /** The rows for factors 1, 2, 3, 4, smoothing as {@code options} says (B-splines if it says none). */
    public static List<Row> of(PlanarFigure figure, InflationOptions options) {
        InflationOptions smoothing = options.smoothing() == Smoothing.NONE ? options.withSmoothing(Smoothing.BSPLINE) : options;
        List<Row> rows = new ArrayList<>();
        for (int factor = 1; factor <= 4; factor++) {
            InflatedFigure raw = Inflation.inflate(figure, smoothing.withElevation(factor).withSmoothing(Smoothing.NONE));
            InflatedFigure smooth = Inflation.inflate(figure, smoothing.withElevation(factor));
            rows.add(new Row(factor, raw.roughness(), smooth.roughness(), raw.sleeveRoughness(), smooth.sleeveRoughness()));
        }
        return rows;
    }

    /** The rows as an aligned text table. */
    public static String format(List<Row> rows) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%-9s %12s %12s %14s %14s %9s%n", "elevation", "roughness", "smoothed",
                "sleeves", "sleeves smooth", "removed"));
        for (Row r : rows) {
            sb.append(String.format(Locale.ROOT, "%-9.0f %12.4f %12.4f %14.4f %14.4f %8.0f%%%n", r.factor(), r.raw(), r.smoothed(),
                    r.rawSleeves(), r.smoothedSleeves(), 100 * r.removed()));
        }
        return sb.toString();
    }
}
