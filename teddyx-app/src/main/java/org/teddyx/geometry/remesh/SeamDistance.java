package org.teddyx.geometry.remesh;

import org.teddyx.mesh.TriangleMesh;

/** The distance from a point to the nearest seam vertex of a figure, brute force over the seam. */
final class SeamDistance {
    private final double[] seam;

    SeamDistance(TriangleMesh figure, boolean[] isSeam) {
        int count = 0;
        for (boolean b : isSeam) {
            count += b ? 1 : 0;
        }
        seam = new double[3 * count];
        for (int v = 0, k = 0; v < isSeam.length; v++) {
            if (isSeam[v]) {
                seam[k++] = figure.x(v);
                seam[k++] = figure.y(v);
                seam[k++] = figure.z(v);
            }
        }
    }

    double distance(double x, double y, double z) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < seam.length; i += 3) {
            double dx = seam[i] - x, dy = seam[i + 1] - y, dz = seam[i + 2] - z;
            best = Math.min(best, dx * dx + dy * dy + dz * dz);
        }
        return Math.sqrt(best);
    }
}
