package org.teddyx.geometry.smoothing;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class HumpRoughnessTest {
    private static AxisCurve path(int n) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        return new AxisCurve(p, false);
    }

    @Test
    void heightsThatChangeLinearlyAlongTheAxisHaveNoRoughnessEvenWhenUnevenlySpaced() {
        Random random = new Random(1);
        int n = 30;
        double[] xyz = new double[3 * n];
        double s = 0;
        for (int i = 0; i < n; i++) {
            s += 0.2 + random.nextDouble();
            xyz[3 * i] = s;
            xyz[3 * i + 2] = 3 + 0.7 * s;
        }
        assertEquals(0, HumpRoughness.of(List.of(path(n)), xyz), 1e-12);
    }

    @Test
    void evenAlternatingHumpsScoreFourTimesTheirAmplitudeOverTheSpacing() {
        int n = 21;
        double spacing = 0.5, amplitude = 0.1;
        double[] xyz = new double[3 * n];
        for (int i = 0; i < n; i++) {
            xyz[3 * i + 1] = i * spacing;
            xyz[3 * i + 2] = 1 + (i % 2 == 0 ? amplitude : -amplitude);
        }
        // (h[i-1] - 2 h[i] + h[i+1]) / spacing = 4 amplitude / spacing at every inner point.
        assertEquals(4 * amplitude / spacing, HumpRoughness.of(List.of(path(n)), xyz), 1e-12);
    }

    @Test
    void roughnessIgnoresTheFiguresScaleAndGrowsWithTheElevation() {
        Random random = new Random(2);
        int n = 25;
        double[] xyz = new double[3 * n];
        for (int i = 0; i < n; i++) {
            xyz[3 * i] = i + random.nextDouble() * 0.3;
            xyz[3 * i + 1] = random.nextDouble() * 0.2;
            xyz[3 * i + 2] = 1 + random.nextDouble();
        }
        double base = HumpRoughness.of(List.of(path(n)), xyz);
        double[] scaled = xyz.clone();
        double[] raised = xyz.clone();
        for (int i = 0; i < scaled.length; i++) {
            scaled[i] *= 7;
            if (i % 3 == 2) {
                raised[i] *= 3;
            }
        }
        assertEquals(base, HumpRoughness.of(List.of(path(n)), scaled), 1e-12 * base);
        assertEquals(3 * base, HumpRoughness.of(List.of(path(n)), raised), 1e-12 * base);
    }
}
