package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;
import org.junit.jupiter.api.Test;

class QuadricFitTest {

    /** A patch of n points on the sphere of radius r around (0, 0, r), with the sphere's normals. */
    private static double[][] spherePatch(double r, int n, double spread, long seed) {
        Random rnd = new Random(seed);
        double[] p = new double[3 * n], nn = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double theta = i == 0 ? 0 : spread * rnd.nextDouble(), phi = 2 * Math.PI * rnd.nextDouble();
            nn[3 * i] = Math.sin(theta) * Math.cos(phi);
            nn[3 * i + 1] = Math.sin(theta) * Math.sin(phi);
            nn[3 * i + 2] = Math.cos(theta);
            for (int k = 0; k < 3; k++) {
                p[3 * i + k] = r * nn[3 * i + k];
            }
        }
        return new double[][] {p, nn};
    }

    @Test
    void aSpherePatchIsRecoveredAndItsInsideIsNegative() {
        double[][] patch = spherePatch(2, 13, 0.3, 1);
        Quadric q = new QuadricFit().fit(patch[0], patch[1], 13);
        // Fresh points of the same patch lie on the fitted surface, within a tiny fraction of the radius.
        double[][] probe = spherePatch(2, 50, 0.25, 2);
        for (int i = 0; i < 50; i++) {
            double d = q.distance(probe[0][3 * i], probe[0][3 * i + 1], probe[0][3 * i + 2]);
            assertTrue(d < 1e-3 * 2, "distance " + d);
        }
        assertTrue(q.value(0, 0, 2.1) > 0);
        assertTrue(q.value(0, 0, 1.9) < 0);
    }

    @Test
    void planarPointsGiveTheirPlaneExactly() {
        Random rnd = new Random(3);
        int n = 12;
        double[] p = new double[3 * n], nn = new double[3 * n];
        double[] normal = {1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)};
        for (int i = 0; i < n; i++) {
            double u = rnd.nextDouble() - 0.5, w = rnd.nextDouble() - 0.5;
            // Two directions in the plane x + y + z = 1.
            p[3 * i] = 1 + u;
            p[3 * i + 1] = -u + w;
            p[3 * i + 2] = -w;
            System.arraycopy(normal, 0, nn, 3 * i, 3);
        }
        Quadric q = new QuadricFit().fit(p, nn, n);
        assertEquals(0, q.distance(3, -1, -1), 1e-9);
        assertEquals(0, q.distance(-2, 5, -2), 1e-9);
        assertEquals(0.5, q.distance(1 + 0.5 / Math.sqrt(3), 0.5 / Math.sqrt(3), 0.5 / Math.sqrt(3)), 1e-9);
    }

    @Test
    void itSolvesTheThesisEquationXEqualsLWLTInverseLWB() {
        double[][] patch = spherePatch(1, 12, 0.4, 4);
        Quadric q = new QuadricFit().fit(patch[0], patch[1], 12);
        // The thesis's normal equations, formed explicitly in the fit's own frame (centred on the
        // first point, scaled by the mean distance), as an independent check of the QR solve.
        double[] p = patch[0], nn = patch[1];
        double scale = 0;
        for (int i = 1; i < 12; i++) {
            scale += Math.sqrt(sq(p[3 * i] - p[0]) + sq(p[3 * i + 1] - p[1]) + sq(p[3 * i + 2] - p[2]));
        }
        scale /= 11;
        DMatrixRMaj l = new DMatrixRMaj(10, 36), w = new DMatrixRMaj(36, 36), b = new DMatrixRMaj(36, 1);
        for (int i = 0; i < 12; i++) {
            for (int side = 0; side < 3; side++) {
                double off = side == 0 ? 0 : side == 1 ? 0.05 : -0.05;
                int col = side * 12 + i;
                double x = (p[3 * i] - p[0]) / scale + off * nn[3 * i];
                double y = (p[3 * i + 1] - p[1]) / scale + off * nn[3 * i + 1];
                double z = (p[3 * i + 2] - p[2]) / scale + off * nn[3 * i + 2];
                double[] column = {x * x, y * y, z * z, x * y, y * z, x * z, x, y, z, 1};
                for (int k = 0; k < 10; k++) {
                    l.set(k, col, column[k]);
                }
                w.set(col, col, side == 0 ? 1 : 0.01);
                b.set(col, 0, side == 0 ? 0 : side == 1 ? 1 : -1);
            }
        }
        DMatrixRMaj lw = new DMatrixRMaj(10, 36), lwlt = new DMatrixRMaj(10, 10), lwb = new DMatrixRMaj(10, 1);
        CommonOps_DDRM.mult(l, w, lw);
        CommonOps_DDRM.multTransB(lw, l, lwlt);
        CommonOps_DDRM.mult(lw, b, lwb);
        DMatrixRMaj x = new DMatrixRMaj(10, 1);
        assertTrue(CommonOps_DDRM.invert(lwlt));
        CommonOps_DDRM.mult(lwlt, lwb, x);
        double[] c = q.coefficients();
        for (int k = 0; k < 10; k++) {
            assertEquals(x.get(k, 0), c[k], 1e-6 * (1 + Math.abs(x.get(k, 0))), "coefficient " + k);
        }
    }

    @Test
    void theFittedSurfaceDoesNotDependOnTheFiguresSize() {
        double[][] small = spherePatch(1, 13, 0.4, 5);
        double[][] big = spherePatch(1, 13, 0.4, 5);
        for (int i = 0; i < big[0].length; i++) {
            big[0][i] *= 1000;
        }
        Quadric qs = new QuadricFit().fit(small[0], small[1], 13);
        Quadric qb = new QuadricFit().fit(big[0], big[1], 13);
        assertEquals(qs.distance(0.1, 0.2, 0.9), qb.distance(100, 200, 900) / 1000, 1e-9);
        double ts = qs.intersectLine(0.3, 0, 1, 0, 0, 1, 1);
        double tb = qb.intersectLine(300, 0, 1000, 0, 0, 1, 1000);
        assertEquals(ts, tb / 1000, 1e-9);
    }

    @Test
    void aLineMeetsTheQuadricWhereTheSphereIs() {
        double[][] patch = spherePatch(1, 13, 0.3, 6);
        Quadric q = new QuadricFit().fit(patch[0], patch[1], 13);
        // From (0.1, 0.1, 1.05) straight down, the sphere is at z = sqrt(1 - 0.02).
        double t = q.intersectLine(0.1, 0.1, 1.05, 0, 0, -1, 0.5);
        assertEquals(1.05 - Math.sqrt(0.98), t, 1e-4);
        assertTrue(Double.isNaN(q.intersectLine(0.1, 0.1, 1.05, 0, 0, -1, 0.01)), "beyond the allowed distance");
    }

    @Test
    void pointsThatSpanNothingGiveNoQuadric() {
        double[] p = {1, 2, 3, 1, 2, 3};
        double[] n = {0, 0, 1, 0, 0, 1};
        assertEquals(null, new QuadricFit().fit(p, n, 2));
    }

    private static double sq(double x) {
        return x * x;
    }
}
