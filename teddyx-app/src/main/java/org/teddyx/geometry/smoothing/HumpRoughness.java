package org.teddyx.geometry.smoothing;

import java.util.List;

/**
 * A number for the thesis's "humps" (Section II, Illustration 20): how much the chordal heights
 * jump up and down along the axis. At each inner point of a curve it takes the second divided
 * difference of height over arc length (exact for unevenly spaced points: a height that changes
 * linearly along the axis scores zero) and multiplies it by the curve's mean spacing, which makes
 * it dimensionless: for evenly spaced points it is {@code (h[i-1] - 2 h[i] + h[i+1]) / spacing}.
 * The roughness is the root mean square of that over every inner point of every curve. A figure
 * scaled as a whole keeps its roughness; doubling the elevation doubles it.
 *
 * <p>The sleeve roughness leaves out the {@link #END_MARGIN} points next to each end of a curve:
 * at a terminal fan or a junction the height changes for reasons of its own (many spokes meet
 * there), which smoothing does not remove because curve ends stay put, while the humps the
 * thesis describes are those along the sleeves between them.
 */
public final class HumpRoughness {
    private HumpRoughness() {}

    /** Points next to each curve end that the sleeve roughness leaves out. */
    public static final int END_MARGIN = 2;

    /** The roughness of the heights ({@code z}) of {@code xyz} along {@code curves}; 0 with no inner point. */
    public static double of(List<AxisCurve> curves, double[] xyz) {
        return of(curves, xyz, 0);
    }

    /** The roughness along the sleeves only, {@link #END_MARGIN} points away from every curve end. */
    public static double ofSleeves(List<AxisCurve> curves, double[] xyz) {
        return of(curves, xyz, END_MARGIN);
    }

    private static double of(List<AxisCurve> curves, double[] xyz, int margin) {
        double sum = 0;
        int count = 0;
        for (AxisCurve curve : curves) {
            int n = curve.size();
            if (n < 3) {
                continue;
            }
            double[] s = new double[n];
            for (int i = 1; i < n; i++) {
                s[i] = s[i - 1] + planarDistance(xyz, curve.point(i - 1), curve.point(i));
            }
            double spacing = s[n - 1] / (n - 1);
            if (spacing == 0) {
                continue;
            }
            for (int i = 1 + margin; i < n - 1 - margin; i++) {
                double ds0 = s[i] - s[i - 1], ds1 = s[i + 1] - s[i];
                if (ds0 == 0 || ds1 == 0) {
                    continue; // coincident points have no slope between them
                }
                double h0 = z(xyz, curve.point(i - 1)), h1 = z(xyz, curve.point(i)), h2 = z(xyz, curve.point(i + 1));
                double second = 2 * ((h2 - h1) / ds1 - (h1 - h0) / ds0) / (ds0 + ds1);
                double r = second * spacing;
                sum += r * r;
                count++;
            }
        }
        return count == 0 ? 0 : Math.sqrt(sum / count);
    }

    private static double z(double[] xyz, int p) {
        return xyz[3 * p + 2];
    }

    private static double planarDistance(double[] xyz, int a, int b) {
        return Math.hypot(xyz[3 * a] - xyz[3 * b], xyz[3 * a + 1] - xyz[3 * b + 1]);
    }
}
