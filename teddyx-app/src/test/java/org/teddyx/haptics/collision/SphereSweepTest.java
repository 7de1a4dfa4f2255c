package org.teddyx.haptics.collision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.haptics.Surfaces;
import org.teddyx.mesh.TriangleMesh;

/**
 * The closed-form time of impact of a moving sphere and a triangle agrees with a fine sampling of
 * the move, each sample's distance found by the test oracle's closest point (Surfaces).
 */
class SphereSweepTest {
    private static final int SAMPLES = 4000;
    private static final double EPS = 1e-9;

    @Test
    void theTimeOfImpactIsWhereTheSampledDistanceFirstReachesTheRadius_onRandomSpheresAndTriangles() {
        Random random = new Random(5);
        int hits = 0, misses = 0;
        for (int n = 0; n < 3000; n++) {
            Case c = Case.random(random, false);
            if (c.distance(0) <= c.rho) {
                continue;
            }
            double t = SphereSweep.timeOfImpact(c.tri, c.p[0], c.p[1], c.p[2], c.d[0], c.d[1], c.d[2], c.rho);
            int first = -1;
            for (int k = 1; k <= SAMPLES && first < 0; k++) {
                if (c.distance((double) k / SAMPLES) <= c.rho) {
                    first = k;
                }
            }
            String where = c.toString();
            if (t == SphereSweep.NONE) {
                misses++;
                for (int k = 0; k <= SAMPLES; k++) {
                    assertTrue(c.distance((double) k / SAMPLES) > c.rho - EPS, "missed a hit at t " + (double) k / SAMPLES + ": " + where);
                }
                continue;
            }
            hits++;
            assertTrue(t >= 0 && t <= 1, "t " + t + ": " + where);
            assertEquals(c.rho, c.distance(t), EPS, "touching at t " + t + ": " + where);
            for (int k = 0; k < SAMPLES && (double) k / SAMPLES < t; k++) {
                assertTrue(c.distance((double) k / SAMPLES) >= c.rho - EPS, "overlapping at t " + (double) k / SAMPLES + " before " + t + ": " + where);
            }
            if (first >= 0) {
                assertTrue(t <= (double) first / SAMPLES + 1e-12, "t " + t + " after the first overlapping sample " + first + ": " + where);
            }
        }
        assertTrue(hits > 800 && misses > 300, "hits " + hits + ", misses " + misses);
    }

    @Test
    void aSphereAlreadyOverlapping_isStoppedAtOnceWhenTheMoveTakesItNearer_andLetGoOtherwise() {
        Random random = new Random(9);
        int stopped = 0, freed = 0;
        for (int n = 0; n < 3000; n++) {
            Case c = Case.random(random, true);
            double f0 = c.distance(0), h = 1e-6, f1 = c.distance(h);
            if (f0 > c.rho || Math.abs(f1 - f0) < 1e-9 * h) {
                continue; // not overlapping, or moving along the surface: no side to take
            }
            double t = SphereSweep.timeOfImpact(c.tri, c.p[0], c.p[1], c.p[2], c.d[0], c.d[1], c.d[2], c.rho);
            if (f1 < f0) {
                assertEquals(0, t, 0, c.toString());
                stopped++;
            } else {
                assertEquals(SphereSweep.NONE, t, 0, c.toString());
                freed++;
            }
        }
        assertTrue(stopped > 300 && freed > 300, "stopped " + stopped + ", freed " + freed);
    }

    /** A random triangle, sphere and move: the move aimed near the triangle so that many hit it. */
    private record Case(double[] tri, double[] p, double[] d, double rho, TriangleMesh mesh) {
        static Case random(Random random, boolean near) {
            double[] tri = new double[9];
            for (int i = 0; i < 9; i++) {
                tri[i] = random.nextGaussian();
            }
            if (random.nextInt(4) == 0) { // a sliver: one corner near the opposite edge's middle
                double s = 0.02 * random.nextDouble();
                for (int k = 0; k < 3; k++) {
                    tri[6 + k] = (tri[k] + tri[3 + k]) / 2 + s * tri[6 + k];
                }
            }
            double rho = 0.05 + random.nextDouble();
            double[] p = new double[3], d = new double[3];
            double spread = near ? 0.7 : 3;
            double scale = 0.05 + 4 * random.nextDouble();
            for (int k = 0; k < 3; k++) {
                double centroid = (tri[k] + tri[3 + k] + tri[6 + k]) / 3;
                p[k] = centroid + spread * random.nextGaussian();
                d[k] = scale * (centroid - p[k] + 0.8 * random.nextGaussian());
            }
            return new Case(tri, p, d, rho, new TriangleMesh(tri.clone(), new int[] {0, 1, 2}));
        }

        double distance(double t) {
            return Surfaces.distanceToTriangle(mesh, 0, p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2], new double[3]);
        }

        @Override
        public String toString() {
            return "triangle " + java.util.Arrays.toString(tri) + " from " + java.util.Arrays.toString(p) + " by "
                    + java.util.Arrays.toString(d) + " radius " + rho;
        }
    }
}
