package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.refine.Figures.Figure;
import org.teddyx.testing.TestFigures;

/**
 * The fit by the normal equations against the Householder QR it replaces, which serves as the
 * oracle: the same quadrics where the normal equations are well-conditioned, and the QR's own
 * answer where they are not.
 */
class QuadricFitSolversTest {
    /** Coefficients agree to this, relative to the largest. */
    private static final double AGREEMENT = 1e-9;

    static List<Figure> figures() {
        List<Figure> all = new ArrayList<>(Figures.all());
        all.add(new Figure("cube sphere of the benchmark (99,372 triangles)", TestFigures.cubeSphere(91)));
        return all;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("figures")
    void onEveryPatchOfAFigureTheNormalEquationsGiveTheQrQuadricWithoutFallingBack(Figure figure) {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(figure.mesh());
        SharpEdges sharp = SharpEdges.detect(mesh, SharpEdges.THESIS_ANGLE);
        QuadricFit fast = fit(QuadricFit.Solver.NORMAL_EQUATIONS), qr = fit(QuadricFit.Solver.QR);
        double worst = 0, smallestPivot = 1;
        List<Patches.Patch> patches = Patches.of(mesh, sharp);
        for (Patches.Patch p : patches) {
            double d = difference(fast.fit(p.points(), p.normals(), p.count()), qr.fit(p.points(), p.normals(), p.count()));
            assertTrue(d < AGREEMENT, figure + ", vertex " + p.vertex() + ": coefficients differ by " + d);
            worst = Math.max(worst, d);
            smallestPivot = Math.min(smallestPivot, fast.smallestPivot());
        }
        System.out.printf("%s: %d patches, coefficients within %.2g of QR, smallest pivot %.2g%n", figure, patches.size(),
                worst, smallestPivot);
        assertEquals(0, fast.fallbacks(), figure + ": fits that fell back to QR");
        // Far from the threshold, not just above it: real patches are well-conditioned.
        assertTrue(smallestPivot > 100 * EquilibratedLdlt.SMALLEST_PIVOT, figure + ": smallest pivot " + smallestPivot);
    }

    @Test
    void onRandomPatchesTheNormalEquationsGiveTheQrQuadric() {
        // Patches of z = k (a x^2 + b y^2 + c xy) of every curvature from flat to strongly bent,
        // from 10 to 25 points, turned, scaled from 1e-3 to 1e2 and moved up to a few thousand
        // units away; every fifth a cloud of points with random normals, fitting nothing well.
        Random rnd = new Random(7);
        QuadricFit fast = fit(QuadricFit.Solver.NORMAL_EQUATIONS), qr = fit(QuadricFit.Solver.QR);
        double worst = 0;
        for (int trial = 0; trial < 5000; trial++) {
            double[][] patch = randomPatch(rnd, trial % 5 == 0);
            int n = patch[0].length / 3;
            double d = difference(fast.fit(patch[0], patch[1], n), qr.fit(patch[0], patch[1], n));
            assertTrue(d < AGREEMENT, "trial " + trial + ": coefficients differ by " + d);
            worst = Math.max(worst, d);
        }
        System.out.printf("random patches: coefficients within %.2g of QR, %d fallbacks%n", worst, fast.fallbacks());
    }

    @Test
    void collinearNeighboursFallBackToQr() {
        // Points on one line with one normal: the y-like terms of the line's frame are all zero.
        double[] dir = unit(1, 2, 3), normal = unit(3, 0, -1);
        int n = 12;
        double[] p = new double[3 * n], nn = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double t = i == 0 ? 0 : (i % 2 == 0 ? 1 : -1) * (0.3 + 0.1 * i);
            for (int k = 0; k < 3; k++) {
                p[3 * i + k] = 5 + t * dir[k];
                nn[3 * i + k] = normal[k];
            }
        }
        assertFallsBackToTheQrQuadric(p, nn, n);
    }

    @Test
    void aPlanarPatchOnTwoLinesFallsBackToQr() {
        // On two parallel lines of a plane, the pair of lines is a quadric through every point
        // and, the normals being the plane's, through every offset point too: rank deficient.
        double[] e1 = unit(1, 1, 0), e2 = unit(-1, 1, 1), normal = cross(e1, e2);
        Random rnd = new Random(11);
        int n = 12;
        double[] p = new double[3 * n], nn = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double s = i == 0 ? 0 : rnd.nextDouble() * 2 - 1, line = i % 2 == 0 ? 0 : 0.5;
            for (int k = 0; k < 3; k++) {
                p[3 * i + k] = s * e1[k] + line * e2[k];
                nn[3 * i + k] = normal[k];
            }
        }
        Quadric q = assertFallsBackToTheQrQuadric(p, nn, n);
        for (int i = 0; i < n; i++) {
            assertEquals(0, q.value(p[3 * i], p[3 * i + 1], p[3 * i + 2]), 1e-9, "point " + i);
        }
    }

    @Test
    void aPlanarPatchInGeneralPositionIsNotRankDeficient() {
        // A quadric through points in general position on a plane, and through their offsets on
        // the two parallel planes at +-0.05, would vanish on three parallel planes: only zero does.
        // So a flat patch needs no fall-back, and in the patch's turned frame it is well-conditioned.
        double[] e1 = unit(1, 1, 0), e2 = unit(-1, 1, 1), normal = cross(e1, e2);
        Random rnd = new Random(12);
        int n = 12;
        double[] p = new double[3 * n], nn = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double s = i == 0 ? 0 : rnd.nextDouble() * 2 - 1, t = i == 0 ? 0 : rnd.nextDouble() * 2 - 1;
            for (int k = 0; k < 3; k++) {
                p[3 * i + k] = 1 + s * e1[k] + t * e2[k];
                nn[3 * i + k] = normal[k];
            }
        }
        QuadricFit fast = fit(QuadricFit.Solver.NORMAL_EQUATIONS);
        double d = difference(fast.fit(p, nn, n), fit(QuadricFit.Solver.QR).fit(p, nn, n));
        assertEquals(0, fast.fallbacks());
        assertTrue(d < AGREEMENT, "coefficients differ by " + d);
        assertTrue(fast.smallestPivot() > 100 * EquilibratedLdlt.SMALLEST_PIVOT, "smallest pivot " + fast.smallestPivot());
    }

    @Test
    void refittingIntoAQuadricGivesTheSameQuadric() {
        double[][] patch = randomPatch(new Random(5), false);
        int n = patch[0].length / 3;
        QuadricFit f = fit(QuadricFit.Solver.NORMAL_EQUATIONS);
        Quadric fresh = f.fit(patch[0], patch[1], n);
        Quadric reused = new Quadric(0, 0, 0, 1, new double[10]);
        assertSame(reused, f.fit(patch[0], patch[1], n, reused));
        assertArrayEquals(fresh.coefficients(), reused.coefficients(), 0);
        assertEquals(fresh.value(0.3, 0.2, 0.1), reused.value(0.3, 0.2, 0.1), 0);
    }

    private static Quadric assertFallsBackToTheQrQuadric(double[] p, double[] nn, int n) {
        QuadricFit fast = fit(QuadricFit.Solver.NORMAL_EQUATIONS);
        Quadric q = fast.fit(p, nn, n);
        assertEquals(1, fast.fallbacks(), "the normal equations were not refused");
        Quadric reference = fit(QuadricFit.Solver.QR).fit(p, nn, n);
        assertNotNull(q);
        assertArrayEquals(reference.coefficients(), q.coefficients(), 0, "not the QR path's quadric");
        return q;
    }

    private static QuadricFit fit(QuadricFit.Solver solver) {
        return new QuadricFit(0.05, 0.01, solver);
    }

    /** The largest coefficient difference relative to the largest coefficient of {@code b}. */
    private static double difference(Quadric a, Quadric b) {
        double[] ca = a.coefficients(), cb = b.coefficients();
        double largest = 0, d = 0;
        for (int k = 0; k < 10; k++) {
            largest = Math.max(largest, Math.abs(cb[k]));
            d = Math.max(d, Math.abs(ca[k] - cb[k]));
        }
        return d / largest;
    }

    /** {points, normals}: the first point is the patch's vertex. */
    private static double[][] randomPatch(Random rnd, boolean cloud) {
        int n = 10 + rnd.nextInt(16);
        double a = rnd.nextGaussian(), b = rnd.nextGaussian(), c = rnd.nextGaussian();
        double bend = Math.pow(10, -3 + 3 * rnd.nextDouble());
        double size = Math.pow(10, -3 + 5 * rnd.nextDouble());
        double[] r = rotation(rnd);
        double[] origin = {1000 * rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()};
        double[] p = new double[3 * n], nn = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double x = i == 0 ? 0 : rnd.nextGaussian(), y = i == 0 ? 0 : rnd.nextGaussian();
            double[] local, normal;
            if (cloud) {
                local = new double[] {x, y, i == 0 ? 0 : rnd.nextGaussian()};
                normal = unit(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian());
            } else {
                local = new double[] {x, y, bend * (a * x * x + b * y * y + c * x * y)};
                normal = unit(-bend * (2 * a * x + c * y), -bend * (2 * b * y + c * x), 1);
            }
            for (int k = 0; k < 3; k++) {
                p[3 * i + k] = origin[k] + size * (r[3 * k] * local[0] + r[3 * k + 1] * local[1] + r[3 * k + 2] * local[2]);
                nn[3 * i + k] = r[3 * k] * normal[0] + r[3 * k + 1] * normal[1] + r[3 * k + 2] * normal[2];
            }
        }
        return new double[][] {p, nn};
    }

    /** A uniformly random rotation, row-major, from a random unit quaternion. */
    private static double[] rotation(Random rnd) {
        double w = rnd.nextGaussian(), x = rnd.nextGaussian(), y = rnd.nextGaussian(), z = rnd.nextGaussian();
        double l = Math.sqrt(w * w + x * x + y * y + z * z);
        w /= l;
        x /= l;
        y /= l;
        z /= l;
        return new double[] {
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
    }

    private static double[] unit(double x, double y, double z) {
        double l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / l, y / l, z / l};
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
}
