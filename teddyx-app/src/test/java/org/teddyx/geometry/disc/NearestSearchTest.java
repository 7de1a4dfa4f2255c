package org.teddyx.geometry.disc;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The bucketed searches of the disc inflation against scans of every point or edge, ties included. */
class NearestSearchTest {
    @Test
    void theBucketedNearestPointIsTheScansIncludingItsTieToTheLowestIndex() {
        Random random = new Random(11);
        for (int trial = 0; trial < 20; trial++) {
            int n = 1 + random.nextInt(400);
            double[] x = new double[n], y = new double[n];
            for (int i = 0; i < n; i++) {
                // Points on an integer grid, some repeated, so that ties are common; some clustered far apart.
                double spread = trial % 3 == 0 ? 1000 : 20;
                x[i] = Math.round(random.nextDouble() * spread) * (i % 7 == 0 ? 10 : 1);
                y[i] = Math.round(random.nextDouble() * spread);
            }
            NearestPoints points = new NearestPoints(x, y);
            for (int q = 0; q < 300; q++) {
                double px = Math.round(random.nextDouble() * 1400 - 200) / (q % 2 == 0 ? 1.0 : 7.0);
                double py = Math.round(random.nextDouble() * 1400 - 200) / (q % 2 == 0 ? 1.0 : 7.0);
                assertEquals(scanPoints(x, y, px, py), points.nearest(px, py), "trial " + trial + " at " + px + ", " + py);
            }
        }
    }

    @Test
    void theBucketedNearestEdgeIsTheScansIncludingItsTieToTheLowestIndex() {
        Random random = new Random(12);
        for (int trial = 0; trial < 20; trial++) {
            int n = 3 + random.nextInt(300);
            double[] x = new double[n], y = new double[n];
            for (int i = 0; i < n; i++) {
                // A star-shaped polygon with integer corners, long and short edges.
                double a = 2 * Math.PI * i / n, r = 50 + Math.round(random.nextDouble() * (trial % 2 == 0 ? 40 : 400));
                x[i] = Math.round(r * Math.cos(a));
                y[i] = Math.round(r * Math.sin(a));
            }
            NearestEdges edges = new NearestEdges(x, y);
            double[] best = new double[1];
            for (int q = 0; q < 300; q++) {
                double px = Math.round(random.nextDouble() * 1200 - 600), py = Math.round(random.nextDouble() * 1200 - 600);
                int expected = scanEdges(x, y, px, py);
                assertEquals(expected, edges.nearest(px, py, (e, qx, qy) -> squared(x, y, e, qx, qy), best), "trial " + trial);
                assertEquals(squared(x, y, expected, px, py), best[0], 0);
            }
        }
    }

    @Test
    void theInterpolationIsExactForALinearFunction_andClampedJustOutsideTheRim() {
        // A fan of triangles about the origin over a hexagon, values 2x - 3y + 1.
        int k = 6;
        double[] x = new double[k + 1], y = new double[k + 1], v = new double[k + 1];
        int[] tris = new int[3 * k];
        for (int i = 0; i < k; i++) {
            x[i + 1] = 10 * Math.cos(2 * Math.PI * i / k);
            y[i + 1] = 10 * Math.sin(2 * Math.PI * i / k);
            tris[3 * i] = 0;
            tris[3 * i + 1] = 1 + i;
            tris[3 * i + 2] = 1 + (i + 1) % k;
        }
        for (int i = 0; i <= k; i++) {
            v[i] = 2 * x[i] - 3 * y[i] + 1;
        }
        DomainInterpolation field = new DomainInterpolation(x, y, tris);
        Random random = new Random(13);
        for (int q = 0; q < 500; q++) {
            double r = 8.5 * Math.sqrt(random.nextDouble()), a = 2 * Math.PI * random.nextDouble();
            double px = r * Math.cos(a), py = r * Math.sin(a);
            assertEquals(2 * px - 3 * py + 1, field.at(v, px, py), 1e-9);
        }
        // Just outside an edge's middle: the value at the edge's middle.
        double mx = (x[1] + x[2]) / 2, my = (y[1] + y[2]) / 2;
        assertEquals(2 * mx - 3 * my + 1, field.at(v, mx * (1 + 1e-9), my * (1 + 1e-9)), 1e-6);
    }

    private static int scanPoints(double[] x, double[] y, double px, double py) {
        double best = Double.POSITIVE_INFINITY;
        int found = -1;
        for (int i = 0; i < x.length; i++) {
            double d = (x[i] - px) * (x[i] - px) + (y[i] - py) * (y[i] - py);
            if (d < best) {
                best = d;
                found = i;
            }
        }
        return found;
    }

    private static int scanEdges(double[] x, double[] y, double px, double py) {
        double best = Double.POSITIVE_INFINITY;
        int found = -1;
        for (int i = 0; i < x.length; i++) {
            double d = squared(x, y, i, px, py);
            if (d < best) {
                best = d;
                found = i;
            }
        }
        return found;
    }

    private static double squared(double[] x, double[] y, int i, double px, double py) {
        int j = (i + 1) % x.length;
        double ex = x[j] - x[i], ey = y[j] - y[i], len2 = ex * ex + ey * ey;
        double t = len2 > 0 ? ((px - x[i]) * ex + (py - y[i]) * ey) / len2 : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double dx = x[i] + t * ex - px, dy = y[i] + t * ey - py;
        return dx * dx + dy * dy;
    }
}
