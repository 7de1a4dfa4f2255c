package org.teddyx.geometry.triangulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.teddyx.geometry.predicates.Predicates;

/** Guibas-Stolfi divide and conquer: empty circumcircles (brute force) and the hull's triangle count. */
class DelaunayDivideAndConquerTest {
    @Test
    void everyCircumcircleIsEmptyAndTheTrianglesFillTheHull() {
        Random rnd = new Random(61);
        DelaunayDivideAndConquer dc = new DelaunayDivideAndConquer();
        for (int k = 0; k < 300; k++) {
            int n = 3 + rnd.nextInt(120);
            double[] x = new double[n], y = new double[n];
            int[] ids = new int[n];
            for (int i = 0; i < n; i++) {
                // Half the sets on a coarse grid: collinear and cocircular points on purpose.
                x[i] = k % 2 == 0 ? rnd.nextDouble() : rnd.nextInt(8) + i * 1e-9;
                y[i] = k % 2 == 0 ? rnd.nextDouble() : rnd.nextInt(8);
                ids[i] = i;
            }
            IntList out = new IntList(6 * n);
            dc.triangulate(x, y, ids, out);
            int[] t = out.toArray();
            for (int j = 0; j < t.length; j += 3) {
                assertTrue(Predicates.orient2d(x[t[j]], y[t[j]], x[t[j + 1]], y[t[j + 1]], x[t[j + 2]], y[t[j + 2]]) > 0);
                for (int p = 0; p < n; p++) {
                    assertTrue(Predicates.incircle(x[t[j]], y[t[j]], x[t[j + 1]], y[t[j + 1]], x[t[j + 2]], y[t[j + 2]],
                            x[p], y[p]) <= 0, "point " + p + " inside a circumcircle, set " + k);
                }
            }
            Coordinate[] cs = new Coordinate[n];
            for (int i = 0; i < n; i++) {
                cs[i] = new Coordinate(x[i], y[i]);
            }
            double hullArea = new GeometryFactory().createMultiPointFromCoords(cs).convexHull().getArea();
            double area = 0;
            for (int j = 0; j < t.length; j += 3) {
                area += 0.5 * ((x[t[j + 1]] - x[t[j]]) * (y[t[j + 2]] - y[t[j]]) - (x[t[j + 2]] - x[t[j]]) * (y[t[j + 1]] - y[t[j]]));
            }
            assertEquals(hullArea, area, 1e-9 * Math.max(1, hullArea), "set " + k);
            TriangleAdjacency.neighbors(t);  // throws when two triangles overlap along an edge
        }
    }
}
