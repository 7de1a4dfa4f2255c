package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.HashSet;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

class QuadricMomentsTest {

    @Test
    void theMomentsAreEveryMonomialOfDegreeAtMostFourOnce() {
        Set<String> seen = new HashSet<>();
        for (int[] e : QuadricMoments.EXPONENTS) {
            assertEquals(true, e[0] + e[1] + e[2] <= 4);
            assertEquals(true, seen.add(e[0] + "," + e[1] + "," + e[2]));
        }
        assertEquals(35, seen.size());
    }

    @Test
    void theyGiveTheNormalEquationsOfTheRows() {
        // Brute force: L W L^T as the sum of w phi phi^T over the rows, L W B as the sum of w b phi.
        Random rnd = new Random(3);
        QuadricMoments moments = new QuadricMoments();
        double[] expected = new double[100], expectedRhs = new double[10];
        moments.clear();
        for (int i = 0; i < 40; i++) {
            double x = rnd.nextGaussian(), y = rnd.nextGaussian(), z = rnd.nextGaussian();
            double w = i % 3 == 0 ? 1 : 0.01, b = i % 3 == 0 ? 0 : i % 3 == 1 ? 1 : -1;
            moments.add(x, y, z, w, b);
            double[] phi = new double[10];
            for (int k = 0; k < 10; k++) {
                int[] e = QuadricMoments.BASIS[k];
                phi[k] = Math.pow(x, e[0]) * Math.pow(y, e[1]) * Math.pow(z, e[2]);
            }
            for (int j = 0; j < 10; j++) {
                expectedRhs[j] += w * b * phi[j];
                for (int k = 0; k < 10; k++) {
                    expected[10 * j + k] += w * phi[j] * phi[k];
                }
            }
        }
        double[] m = new double[100], rhs = new double[10];
        moments.normalEquations(m, rhs);
        for (int k = 0; k < 100; k++) {
            assertEquals(expected[k], m[k], 1e-12 * (1 + Math.abs(expected[k])), "entry " + k / 10 + ", " + k % 10);
        }
        for (int k = 0; k < 10; k++) {
            assertEquals(expectedRhs[k], rhs[k], 1e-12 * (1 + Math.abs(expectedRhs[k])), "right-hand side " + k);
        }
    }
}
