package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.junit.jupiter.api.Test;

class EquilibratedLdltTest {

    @Test
    void itSolvesBadlyScaledLeastSquaresLikeAQrOfTheRows() {
        // Columns scaled from 1e-4 to 1e4 square to a 1e16 spread on the diagonal of A^T A, which
        // equilibration takes out again: the answer is as good as the QR's.
        Random rnd = new Random(1);
        for (int trial = 0; trial < 200; trial++) {
            int rows = 12 + rnd.nextInt(30), n = 10;
            DMatrixRMaj a = new DMatrixRMaj(rows, n), b = new DMatrixRMaj(rows, 1), x = new DMatrixRMaj(n, 1);
            double[] columnScale = new double[n];
            for (int j = 0; j < n; j++) {
                columnScale[j] = Math.pow(10, -4 + 8 * rnd.nextDouble());
            }
            for (int i = 0; i < rows; i++) {
                for (int j = 0; j < n; j++) {
                    a.set(i, j, columnScale[j] * rnd.nextGaussian());
                }
                b.set(i, 0, rnd.nextGaussian());
            }
            LinearSolverDense<DMatrixRMaj> qr = LinearSolverFactory_DDRM.leastSquares(rows, n);
            assertTrue(qr.setA(a.copy()));
            qr.solve(b.copy(), x);
            double[] m = new double[n * n], r = new double[n], got = new double[n];
            for (int i = 0; i < rows; i++) {
                for (int j = 0; j < n; j++) {
                    r[j] += a.get(i, j) * b.get(i, 0);
                    for (int k = 0; k < n; k++) {
                        m[j * n + k] += a.get(i, j) * a.get(i, k);
                    }
                }
            }
            EquilibratedLdlt ldlt = new EquilibratedLdlt(n);
            assertTrue(ldlt.solve(m, r, got), "trial " + trial + ": refused, smallest pivot " + ldlt.smallestPivot());
            for (int j = 0; j < n; j++) {
                // Compare in the unknowns' own scale: x_j times its column's size.
                assertEquals(x.get(j, 0) * columnScale[j], got[j] * columnScale[j], 1e-9, "trial " + trial + ", x" + j);
            }
        }
    }

    @Test
    void aMissingUnknownIsRefusedAndXLeftAlone() {
        double[] m = {4, 1, 0, 1, 3, 0, 0, 0, 0};
        double[] x = {7, 7, 7};
        EquilibratedLdlt ldlt = new EquilibratedLdlt(3);
        assertFalse(ldlt.solve(m, new double[] {1, 2, 0}, x));
        assertEquals(0, ldlt.smallestPivot());
        assertArrayEquals(new double[] {7, 7, 7}, x);
        // A diagonal entry 1e-20 of the largest is no better than none.
        m[8] = 4e-20;
        assertFalse(ldlt.solve(m, new double[] {1, 2, 0}, x));
    }

    @Test
    void dependentColumnsAreRefusedByTheirPivot() {
        // The normal equations of rows whose third column is the sum of the first two.
        Random rnd = new Random(2);
        double[] m = new double[9];
        for (int i = 0; i < 20; i++) {
            double u = rnd.nextGaussian(), v = rnd.nextGaussian();
            double[] row = {u, v, u + v};
            for (int j = 0; j < 3; j++) {
                for (int k = 0; k < 3; k++) {
                    m[3 * j + k] += row[j] * row[k];
                }
            }
        }
        EquilibratedLdlt ldlt = new EquilibratedLdlt(3);
        assertFalse(ldlt.solve(m, new double[] {1, 1, 1}, new double[3]));
        assertTrue(ldlt.smallestPivot() < 1e-12, "smallest pivot " + ldlt.smallestPivot());
    }

    @Test
    void aWellConditionedSystemIsSolvedExactlyEnough() {
        double[] m = {4, 2, 0, 2, 5, 1, 0, 1, 3};
        double[] expected = {1, -2, 3};
        double[] r = new double[3];
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 3; k++) {
                r[i] += m[3 * i + k] * expected[k];
            }
        }
        double[] x = new double[3];
        EquilibratedLdlt ldlt = new EquilibratedLdlt(3);
        assertTrue(ldlt.solve(m, r, x));
        assertArrayEquals(expected, x, 1e-14);
        assertTrue(ldlt.smallestPivot() > 0.5 && ldlt.smallestPivot() <= 1, "smallest pivot " + ldlt.smallestPivot());
    }
}
