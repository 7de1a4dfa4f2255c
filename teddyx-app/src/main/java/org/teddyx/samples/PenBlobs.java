package org.teddyx.samples;

import java.util.Random;
import org.teddyx.geometry.stroke.Stroke;

/**
 * Generated strokes of any number of points, as a pen draws a wobbly blob: an oval with two
 * harmonics and a little noise, the same for a seed. The benchmarks use them to time strokes of a
 * given size.
 */
public final class PenBlobs {
    private PenBlobs() {}

    /** A blob of {@code n} points (sketchpad coordinates, about 400 by 300 across). */
    public static Stroke of(int n, Random rnd) {
        double[] x = new double[n], y = new double[n];
        double p1 = rnd.nextDouble() * 6, p2 = rnd.nextDouble() * 6;
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            double r = 1 + 0.3 * Math.sin(3 * a + p1) + 0.12 * Math.cos(7 * a + p2) + 0.002 * (rnd.nextDouble() - 0.5);
            x[i] = 400 + 200 * r * Math.cos(a);
            y[i] = 300 + 150 * r * Math.sin(a);
        }
        return Stroke.of(x, y, null);
    }
}
