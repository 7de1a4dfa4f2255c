package org.teddyx.geometry.extrusion;

import java.util.Random;
import org.teddyx.mesh.TriangleMesh;

/**
 * A base loop and a silhouette drawn at random over a figure, as a user would draw an arm: an
 * ellipse inside the figure's outline (with a margin), and from one side of it to the opposite
 * side an arm of a random length, taper and lean ending in a round tip.
 */
final class Drawn {
    final double[] baseX;
    final double[] baseY;
    final double[] silX;
    final double[] silY;
    /** The silhouette's reach: its farthest point's distance from the middle of its ends. */
    final double reach;
    /** The point of the surface under the middle of the silhouette's ends. */
    final double[] foot;

    private Drawn(double[] baseX, double[] baseY, double[] silX, double[] silY, double reach, double[] foot) {
        this.baseX = baseX;
        this.baseY = baseY;
        this.silX = silX;
        this.silY = silY;
        this.reach = reach;
        this.foot = foot;
    }

    static Drawn random(Random random, TriangleMesh figure, boolean back) {
        return random(random, figure, back, 1);
    }

    /** The same, {@code bold} (1 for the usual) widening the ranges of size, length and lean and narrowing the margin. */
    static Drawn random(Random random, TriangleMesh figure, boolean back, double bold) {
        double[] b = figure.bounds();
        double w = b[3] - b[0], h = b[4] - b[1], size = Math.hypot(w, h);
        for (int attempt = 0; attempt < 1000; attempt++) {
            double cx = 0.5 * (b[0] + b[3]) + (random.nextDouble() - 0.5) * 0.5 * w;
            double cy = 0.5 * (b[1] + b[4]) + (random.nextDouble() - 0.5) * 0.5 * h;
            double r = (0.06 + 0.06 * bold * random.nextDouble()) * size, aspect = 0.7 + 0.6 * random.nextDouble();
            double turn = random.nextDouble() * Math.PI;
            int n = 40;
            double[] x = new double[n], y = new double[n];
            boolean inside = true;
            for (int i = 0; i < n && inside; i++) {
                double a = 2 * Math.PI * i / n, u = r * Math.cos(a), v = r * aspect * Math.sin(a);
                x[i] = cx + u * Math.cos(turn) - v * Math.sin(turn);
                y[i] = cy + u * Math.sin(turn) + v * Math.cos(turn);
                // A margin: the loop widened by a half lies over the figure too.
                inside = !Double.isNaN(height(figure, x[i], y[i], back))
                        && !Double.isNaN(height(figure, cx + (1 + 0.5 / bold) * (x[i] - cx), cy + (1 + 0.5 / bold) * (y[i] - cy), back));
            }
            if (!inside) {
                continue;
            }
            int i0 = random.nextInt(n), i1 = (i0 + n / 2) % n;
            double sx0 = x[i0], sy0 = y[i0], sx1 = x[i1], sy1 = y[i1];
            double half = 0.5 * Math.hypot(sx1 - sx0, sy1 - sy0);
            double ex = (sx1 - sx0) / (2 * half), ey = (sy1 - sy0) / (2 * half), fx = -ey, fy = ex;
            double mx = 0.5 * (sx0 + sx1), my = 0.5 * (sy0 + sy1);
            double length = (0.15 + 0.25 * bold * random.nextDouble()) * size, taper = 0.5 * random.nextDouble();
            double lean = (random.nextDouble() - 0.5) * 0.4 * bold * length;
            int k = 30;
            double[] px = new double[2 * k + 1], py = new double[2 * k + 1];
            for (int i = 0; i <= k; i++) {
                double t = (double) i / k;
                // The arm's half-width: tapered, rounded at the tip (a quarter ellipse over its last part).
                double hw = half * (1 - taper * t) * Math.sqrt(Math.max(0, 1 - Math.pow(t, 6)));
                double ax = mx + t * length * fx + lean * t * t * ex, ay = my + t * length * fy + lean * t * t * ey;
                px[i] = ax - hw * ex;
                py[i] = ay - hw * ey;
                px[2 * k - i] = ax + hw * ex;
                py[2 * k - i] = ay + hw * ey;
            }
            double reach = 0;
            for (int i = 0; i < px.length; i++) {
                reach = Math.max(reach, Math.hypot(px[i] - mx, py[i] - my));
            }
            double[] foot = {mx, my, height(figure, mx, my, back)};
            return new Drawn(x, y, px, py, reach, foot);
        }
        throw new IllegalStateException("no base loop fits inside " + figure);
    }

    /**
     * The same base loop with a cavity's profile for its silhouette instead of an arm: from one
     * side of the loop to the opposite side, a round-bottomed U {@code depth} deep and narrowing
     * by {@code taper} (the CLI's strokes: which side of its ends it goes to does not matter).
     */
    Drawn cavity(double depth, double taper) {
        double sx0 = silX[0], sy0 = silY[0], sx1 = silX[silX.length - 1], sy1 = silY[silY.length - 1];
        double half = 0.5 * Math.hypot(sx1 - sx0, sy1 - sy0);
        double ex = (sx1 - sx0) / (2 * half), ey = (sy1 - sy0) / (2 * half);
        double mx = 0.5 * (sx0 + sx1), my = 0.5 * (sy0 + sy1);
        double fx = -ey, fy = ex;
        int k = 30;
        double[] px = new double[2 * k + 1], py = new double[2 * k + 1];
        for (int i = 0; i <= k; i++) {
            double t = (double) i / k;
            double hw = half * (1 - taper * t) * Math.sqrt(Math.max(0, 1 - Math.pow(t, 6)));
            double ax = mx + t * depth * fx, ay = my + t * depth * fy;
            px[i] = ax - hw * ex;
            py[i] = ay - hw * ey;
            px[2 * k - i] = ax + hw * ex;
            py[2 * k - i] = ay + hw * ey;
        }
        return new Drawn(baseX, baseY, px, py, depth, foot);
    }

    /** The farthest distance of the new part's vertices (numbered last) from the foot. */
    double partReach(Extruded e) {
        TriangleMesh m = e.mesh();
        double best = 0;
        for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
            best = Math.max(best, Math.sqrt(Math.pow(m.x(v) - foot[0], 2) + Math.pow(m.y(v) - foot[1], 2) + Math.pow(m.z(v) - foot[2], 2)));
        }
        return best;
    }

    /** The surface's height over (x, y) seen from +z (from -z with back), brute force, or NaN. */
    static double height(TriangleMesh m, double x, double y, boolean back) {
        double best = Double.NaN;
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
            double d = (m.x(b) - m.x(a)) * (m.y(c) - m.y(a)) - (m.x(c) - m.x(a)) * (m.y(b) - m.y(a));
            if (d == 0) {
                continue;
            }
            double u = ((x - m.x(a)) * (m.y(c) - m.y(a)) - (m.x(c) - m.x(a)) * (y - m.y(a))) / d;
            double v = ((m.x(b) - m.x(a)) * (y - m.y(a)) - (x - m.x(a)) * (m.y(b) - m.y(a))) / d;
            if (u < 0 || v < 0 || u + v > 1) {
                continue;
            }
            double z = m.z(a) + u * (m.z(b) - m.z(a)) + v * (m.z(c) - m.z(a));
            if (Double.isNaN(best) || (back ? z < best : z > best)) {
                best = z;
            }
        }
        return best;
    }
}
