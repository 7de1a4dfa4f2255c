package org.teddyx.geometry.extrusion;

import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.mesh.TriangleMesh;

/**
 * The figure seen along its z axis: which of its triangles lie over a point of the x-y plane
 * (decided with the exact orientation test) and at what height, for the base loop's sheet and
 * for whether a point lies inside the figure (the surface over it crossed an odd number of times).
 */
final class FigureShadow {
    private final TriangleMesh figure;
    /** Each triangle's x-y box: min x, min y, max x, max y. */
    private final double[] box;

    FigureShadow(TriangleMesh figure) {
        this.figure = figure;
        int t = figure.triangleCount();
        box = new double[4 * t];
        for (int f = 0; f < t; f++) {
            double ax = Double.POSITIVE_INFINITY, ay = Double.POSITIVE_INFINITY, bx = Double.NEGATIVE_INFINITY, by = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < 3; k++) {
                int v = figure.corner(f, k);
                ax = Math.min(ax, figure.x(v));
                ay = Math.min(ay, figure.y(v));
                bx = Math.max(bx, figure.x(v));
                by = Math.max(by, figure.y(v));
            }
            box[4 * f] = ax;
            box[4 * f + 1] = ay;
            box[4 * f + 2] = bx;
            box[4 * f + 3] = by;
        }
    }

    /** The height of the sheet over (qx, qy): the highest surface there (lowest for the back), or NaN. */
    double sheetHeight(double qx, double qy, boolean back) {
        double best = Double.NaN;
        for (int f = 0; f < figure.triangleCount(); f++) {
            double z = heightIn(f, qx, qy);
            if (!Double.isNaN(z) && (Double.isNaN(best) || (back ? z < best : z > best))) {
                best = z;
            }
        }
        return best;
    }

    /** Whether (qx, qy, qz) lies inside the figure: the surface above it is crossed an odd number of times. */
    boolean inside(double qx, double qy, double qz) {
        int above = 0;
        for (int f = 0; f < figure.triangleCount(); f++) {
            double z = heightIn(f, qx, qy);
            if (z > qz) {
                above++;
            }
        }
        return above % 2 == 1;
    }

    /** The height of triangle f over (qx, qy) when its x-y shadow holds the point, else NaN. */
    private double heightIn(int f, double qx, double qy) {
        if (qx < box[4 * f] || qx > box[4 * f + 2] || qy < box[4 * f + 1] || qy > box[4 * f + 3]) {
            return Double.NaN;
        }
        int a = figure.corner(f, 0), b = figure.corner(f, 1), c = figure.corner(f, 2);
        double ax = figure.x(a), ay = figure.y(a), bx = figure.x(b), by = figure.y(b), cx = figure.x(c), cy = figure.y(c);
        int turn = Predicates.orient2d(ax, ay, bx, by, cx, cy);
        if (turn == 0) {
            return Double.NaN; // seen edge-on: the triangles beside it answer
        }
        if (Predicates.orient2d(ax, ay, bx, by, qx, qy) * turn < 0 || Predicates.orient2d(bx, by, cx, cy, qx, qy) * turn < 0
                || Predicates.orient2d(cx, cy, ax, ay, qx, qy) * turn < 0) {
            return Double.NaN;
        }
        double d = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
        double u = ((qx - ax) * (cy - ay) - (cx - ax) * (qy - ay)) / d, v = ((bx - ax) * (qy - ay) - (qx - ax) * (by - ay)) / d;
        return figure.z(a) + u * (figure.z(b) - figure.z(a)) + v * (figure.z(c) - figure.z(a));
    }
}
