package org.teddyx.geometry.smoothing;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

class AxisCurvesTest {
    @Test
    void aYShapedAxisSplitsIntoThreeCurvesAtItsJunction() {
        // 0 is the junction; arms 0-1-2-3, 0-4-5, 0-6.
        int[] edges = {0, 1, 1, 2, 2, 3, 0, 4, 4, 5, 0, 6};
        List<AxisCurve> curves = AxisCurves.split(7, edges, new int[0]);
        assertEquals(3, curves.size());
        for (AxisCurve c : curves) {
            assertTrue(c.point(0) == 0 || c.point(c.size() - 1) == 0, "every curve ends at the junction: " + c);
            assertEquals(false, c.closed());
        }
        assertEveryEdgeOnce(edges, curves);
    }

    @Test
    void aMarkedBreakPointSplitsACurve() {
        int[] edges = {0, 1, 1, 2, 2, 3};
        assertEquals(1, AxisCurves.split(4, edges, new int[0]).size());
        assertEquals(2, AxisCurves.split(4, edges, new int[] {2}).size());
    }

    @Test
    void aLoopWithNoBreakPointIsOneClosedCurve() {
        int[] edges = {0, 1, 1, 2, 2, 3, 3, 0};
        List<AxisCurve> curves = AxisCurves.split(4, edges, new int[0]);
        assertEquals(1, curves.size());
        assertTrue(curves.get(0).closed());
        assertEquals(4, curves.get(0).size());
    }

    @Test
    void randomTreesSplitIntoCurvesThatCoverEachEdgeOnceAndEndAtBreakPoints() {
        Random random = new Random(7);
        for (int round = 0; round < 200; round++) {
            int n = 2 + random.nextInt(60);
            int[] edges = new int[2 * (n - 1)];
            int[] degree = new int[n];
            for (int v = 1; v < n; v++) {
                int parent = random.nextInt(v);
                edges[2 * (v - 1)] = parent;
                edges[2 * (v - 1) + 1] = v;
                degree[parent]++;
                degree[v]++;
            }
            List<AxisCurve> curves = AxisCurves.split(n, edges, new int[0]);
            assertEveryEdgeOnce(edges, curves);
            for (AxisCurve c : curves) {
                assertTrue(degree[c.point(0)] != 2 && degree[c.point(c.size() - 1)] != 2, "ends are break points: " + c);
                for (int i = 1; i + 1 < c.size(); i++) {
                    assertEquals(2, degree[c.point(i)], "inner points have degree 2: " + c);
                }
            }
        }
    }

    private static void assertEveryEdgeOnce(int[] edges, List<AxisCurve> curves) {
        Set<Long> expected = new HashSet<>();
        for (int e = 0; e < edges.length / 2; e++) {
            expected.add(key(edges[2 * e], edges[2 * e + 1]));
        }
        Set<Long> seen = new HashSet<>();
        int count = 0;
        for (AxisCurve c : curves) {
            int segments = c.closed() ? c.size() : c.size() - 1;
            for (int i = 0; i < segments; i++) {
                seen.add(key(c.point(i), c.point((i + 1) % c.size())));
                count++;
            }
        }
        assertEquals(expected, seen);
        assertEquals(expected.size(), count, "an edge is in two curves");
    }

    private static long key(int a, int b) {
        return ((long) Math.min(a, b) << 32) | Math.max(a, b);
    }
}
