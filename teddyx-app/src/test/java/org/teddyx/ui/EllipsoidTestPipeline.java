package org.teddyx.ui;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

/**
 * A stand-in for the real pipeline in UI tests, so the window can be driven end to end: it
 * refuses strokes that cross themselves (brute force over segment pairs), fans the stroke about
 * its centroid for the triangle overlays and makes an ellipsoid as wide and tall as the stroke,
 * its depth set by the elevation. Not a Teddy figure: only something whose shape follows the
 * stroke and the parameters, so a test can see that the window shows the right one.
 */
final class EllipsoidTestPipeline implements FigurePipeline {
    /** Pad pixels per figure unit. */
    static final double PIXELS_PER_UNIT = 100;

    final List<FigureParameters> calls = new CopyOnWriteArrayList<>();
    volatile TriangleMesh lastFigure;

    @Override
    public FigureResult build(SketchedStroke s, FigureParameters p) throws InvalidStrokeException {
        calls.add(p);
        int n = s.pointCount();
        for (int i = 0; i < n; i++) {
            for (int j = i + 2; j < n; j++) {
                if (i == 0 && j == n - 1) {
                    continue; // neighbours through the closing segment
                }
                double[] x = crossing(s, i, (i + 1) % n, j, (j + 1) % n);
                if (x != null) {
                    throw new InvalidStrokeException("it crosses itself: segments " + i + " and " + j + " meet at ("
                            + Math.round(x[0]) + ", " + Math.round(x[1]) + ")", x);
                }
            }
        }
        double minX = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, minY = Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        double cx = 0, cy = 0;
        for (int i = 0; i < n; i++) {
            minX = Math.min(minX, s.x(i));
            maxX = Math.max(maxX, s.x(i));
            minY = Math.min(minY, s.y(i));
            maxY = Math.max(maxY, s.y(i));
            cx += s.x(i) / n;
            cy += s.y(i) / n;
        }
        double[] polygon = new double[4 * n];
        double[] fan = new double[6 * n];
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            System.arraycopy(new double[] {s.x(i), s.y(i), s.x(j), s.y(j)}, 0, polygon, 4 * i, 4);
            System.arraycopy(new double[] {cx, cy, s.x(i), s.y(i), s.x(j), s.y(j)}, 0, fan, 6 * i, 6);
        }
        double[] axis = {minX + 0.2 * (maxX - minX), cy, maxX - 0.2 * (maxX - minX), cy};
        double rx = (maxX - minX) / 2 / PIXELS_PER_UNIT, ry = (maxY - minY) / 2 / PIXELS_PER_UNIT;
        double rz = p.elevation() * Math.min(rx, ry) / 2;
        TriangleMesh unit = Icosphere.create(3, 1);
        double[] v = unit.positions();
        for (int i = 0; i < v.length; i += 3) {
            v[i] *= rx;
            v[i + 1] *= ry;
            v[i + 2] *= rz;
        }
        TriangleMesh figure = new TriangleMesh(v, unit.triangles());
        lastFigure = figure;
        return new FigureResult(List.of(
                StageOverlay.ofSegments(StageOverlay.Stage.POLYGON, polygon),
                StageOverlay.ofTriangles(StageOverlay.Stage.CDT, fan),
                StageOverlay.ofSegments(StageOverlay.Stage.CHORDAL_AXIS, axis),
                StageOverlay.ofTriangles(StageOverlay.Stage.PRUNED_TRIANGULATION, fan)), figure);
    }

    /** Where segment ab meets segment cd (crossing or touching), or {@code null}. */
    private static double[] crossing(SketchedStroke s, int a, int b, int c, int d) {
        double ax = s.x(a), ay = s.y(a), bx = s.x(b), by = s.y(b), qx = s.x(c), qy = s.y(c), dx = s.x(d), dy = s.y(d);
        double den = (bx - ax) * (dy - qy) - (by - ay) * (dx - qx);
        if (den == 0) {
            return null;
        }
        double t = ((qx - ax) * (dy - qy) - (qy - ay) * (dx - qx)) / den;
        double u = ((qx - ax) * (by - ay) - (qy - ay) * (bx - ax)) / den;
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) {
            return new double[] {ax + t * (bx - ax), ay + t * (by - ay)};
        }
        return null;
    }
}
