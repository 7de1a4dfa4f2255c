package org.teddyx.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The one percentile definition the quality figures and every benchmark use: nearest rank. */
class DistributionTest {
    @Test
    void theNearestRankIsTheSmallestValueThatAtLeastTheFractionDoNotExceed() {
        double[] d = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        long[] l = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        double[][] cases = {{0.5, 5}, {0.9, 9}, {0.91, 10}, {0.99, 10}, {1, 10}, {0.05, 1}, {0.1, 1}, {0.11, 2}};
        for (double[] c : cases) {
            assertEquals(c[1], Distribution.rank(d, c[0]), "p " + c[0]);
            assertEquals((long) c[1], Distribution.rank(l, c[0]), "p " + c[0] + ", whole numbers");
        }
        assertEquals(7, Distribution.rank(new long[] {7}, 0.99));
        Distribution s = Distribution.of(new double[] {10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
        assertEquals(5, s.median());
        assertEquals(10, s.p99());
        assertEquals(5.5, s.mean());
    }
}
