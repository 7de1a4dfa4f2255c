package org.teddyx.geometry.inflation;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The parameters that shape the figure (thesis Section II): the elevation factor and how the
 * distance it multiplies is measured, the roundness of the arcs, and the smoothing of the axis.
 *
 * @param elevation the elevation factor (the thesis's size factor; 1 by default)
 * @param mode how a chordal point's distance to the stroke is estimated
 * @param roundness points inserted into each arc (0: straight edges, a crystalline figure)
 * @param smoothing whether the chordal axis is smoothed with B-splines
 * @param iterations rounds of B-spline smoothing
 */
public record InflationOptions(double elevation, ElevationMode mode, int roundness, Smoothing smoothing, int iterations) {
    /** The defaults: the thesis's elevation (factor 1), roundness 4, three rounds of B-spline smoothing. */
    public static final InflationOptions DEFAULT = new InflationOptions(1, ElevationMode.THESIS, 4, Smoothing.BSPLINE, 3);

    public InflationOptions {
        if (!(elevation > 0) || !Double.isFinite(elevation)) {
            throw new IllegalArgumentException("elevation factor must be positive and finite, got " + elevation);
        }
        if (roundness < 0 || roundness > 64) {
            throw new IllegalArgumentException("roundness must be 0..64, got " + roundness);
        }
        if (iterations < 0 || iterations > 1000) {
            throw new IllegalArgumentException("iterations must be 0..1000, got " + iterations);
        }
        if (mode == null || smoothing == null) {
            throw new IllegalArgumentException("elevation mode and smoothing must be given");
        }
    }

    public InflationOptions withElevation(double factor) {
        return new InflationOptions(factor, mode, roundness, smoothing, iterations);
    }

    public InflationOptions withMode(ElevationMode m) {
        return new InflationOptions(elevation, m, roundness, smoothing, iterations);
    }

    public InflationOptions withRoundness(int r) {
        return new InflationOptions(elevation, mode, r, smoothing, iterations);
    }

    public InflationOptions withSmoothing(Smoothing s) {
        return new InflationOptions(elevation, mode, roundness, s, iterations);
    }

    public InflationOptions withIterations(int k) {
        return new InflationOptions(elevation, mode, roundness, smoothing, k);
    }

    /** The parameters by name, as the OBJ header and the report print them. */
    public Map<String, String> describe() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("elevation", Double.toString(elevation));
        m.put("elevation-mode", mode.word());
        m.put("roundness", Integer.toString(roundness));
        m.put("smooth", smoothing.word());
        m.put("iterations", Integer.toString(smoothing == Smoothing.NONE ? 0 : iterations));
        return m;
    }
}
