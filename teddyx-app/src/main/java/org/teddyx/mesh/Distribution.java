package org.teddyx.mesh;

import java.util.Arrays;
import java.util.Locale;

/** A summary of many values: extremes, quartiles, 5th, 95th and 99th percentiles and mean. */
public record Distribution(int count, double min, double p5, double p25, double median, double p75, double p95,
        double p99, double max, double mean) {

    /** Summarises {@code values} (nearest-rank percentiles). */
    public static Distribution of(double[] values) {
        if (values.length == 0) {
            return new Distribution(0, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN,
                    Double.NaN, Double.NaN, Double.NaN);
        }
        double[] s = values.clone();
        Arrays.sort(s);
        double sum = 0;
        for (double v : s) {
            sum += v;
        }
        return new Distribution(s.length, s[0], rank(s, 0.05), rank(s, 0.25), rank(s, 0.5), rank(s, 0.75),
                rank(s, 0.95), rank(s, 0.99), s[s.length - 1], sum / s.length);
    }

    /**
     * The nearest-rank {@code p}-quantile (0 < p <= 1) of values sorted ascending: the smallest
     * value that at least a fraction {@code p} of them do not exceed.
     */
    public static double rank(double[] sorted, double p) {
        int i = (int) Math.ceil(p * sorted.length) - 1;
        return sorted[Math.max(0, Math.min(sorted.length - 1, i))];
    }

    /** {@link #rank(double[], double)} of times or counts: the one percentile every benchmark prints. */
    public static long rank(long[] sorted, double p) {
        int i = (int) Math.ceil(p * sorted.length) - 1;
        return sorted[Math.max(0, Math.min(sorted.length - 1, i))];
    }

    /** One line: "min 12.3  p5 ...  mean ...". */
    public String format(String number) {
        return String.format(Locale.ROOT, "min " + number + "  p5 " + number + "  p25 " + number + "  median " + number
                + "  p75 " + number + "  p95 " + number + "  max " + number + "  mean " + number,
                min, p5, p25, median, p75, p95, max, mean);
    }
}
