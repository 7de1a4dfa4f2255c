package org.teddyx.geometry.inflation;

import java.util.ArrayList;
import java.util.List;

/**
 * Builds flat figures by hand for tests, standing in for the 2D pipeline: points, triangles in
 * either order (turned counter-clockwise here), axis edges, and a few shapes the thesis works
 * on: a fan about one chordal point (a circle, any star-shaped outline), a sleeve cut along its
 * chordal axis the way the CDT and the pruning leave it (a zigzag of rungs and diagonals, the
 * shape that grows the thesis's "humps"), and three such arms around a junction triangle.
 */
final class FigureBuilder {
    private final List<double[]> points = new ArrayList<>();
    private final List<Boolean> chordal = new ArrayList<>();
    private final List<int[]> triangles = new ArrayList<>();
    private final List<int[]> axis = new ArrayList<>();

    int boundary(double x, double y) {
        points.add(new double[] {x, y});
        chordal.add(false);
        return points.size() - 1;
    }

    int chordal(double x, double y) {
        points.add(new double[] {x, y});
        chordal.add(true);
        return points.size() - 1;
    }

    double[] at(int p) {
        return points.get(p).clone();
    }

    void triangle(int a, int b, int c) {
        double[] pa = points.get(a), pb = points.get(b), pc = points.get(c);
        double cross = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
        triangles.add(cross >= 0 ? new int[] {a, b, c} : new int[] {a, c, b});
    }

    void axis(int a, int b) {
        axis.add(new int[] {a, b});
    }

    PlanarFigure build() {
        double[] xy = new double[2 * points.size()];
        boolean[] flags = new boolean[points.size()];
        for (int i = 0; i < points.size(); i++) {
            xy[2 * i] = points.get(i)[0];
            xy[2 * i + 1] = points.get(i)[1];
            flags[i] = chordal.get(i);
        }
        int[] t = new int[3 * triangles.size()];
        for (int i = 0; i < triangles.size(); i++) {
            System.arraycopy(triangles.get(i), 0, t, 3 * i, 3);
        }
        int[] a = new int[2 * axis.size()];
        for (int i = 0; i < axis.size(); i++) {
            System.arraycopy(axis.get(i), 0, a, 2 * i, 2);
        }
        return new PlanarFigure(xy, flags, t, a);
    }

    /** A polygon fanned about one chordal point {@code (cx, cy)} from which all of it is visible. */
    static PlanarFigure fan(double[] outline, double cx, double cy) {
        FigureBuilder b = new FigureBuilder();
        int centre = b.chordal(cx, cy);
        int n = outline.length / 2;
        int[] ring = new int[n];
        for (int i = 0; i < n; i++) {
            ring[i] = b.boundary(outline[2 * i], outline[2 * i + 1]);
        }
        for (int i = 0; i < n; i++) {
            b.triangle(centre, ring[i], ring[(i + 1) % n]);
        }
        return b.build();
    }

    /** A regular {@code n}-gon of circumradius {@code r} about the origin, fanned about its centre. */
    static PlanarFigure regularPolygon(int n, double r) {
        double[] outline = new double[2 * n];
        for (int i = 0; i < n; i++) {
            outline[2 * i] = r * Math.cos(2 * Math.PI * i / n);
            outline[2 * i + 1] = r * Math.sin(2 * Math.PI * i / n);
        }
        return fan(outline, 0, 0);
    }

    /**
     * A sleeve: two chains of boundary points {@code bottom[i]} and {@code top[i]} (i = 0..n),
     * rungs bottom[i]-top[i], diagonals bottom[i]-top[i+1], cut along the chordal axis through the
     * midpoints of the inner edges. A free end gets a half-disk cap of {@code capPoints} points
     * fanned about the end's last chordal point; an end given a chordal point instead is joined
     * there (its rung is then an inner edge with that midpoint).
     *
     * @return the chordal points along the axis, in order
     */
    List<Integer> sleeve(int[] bottom, int[] top, int startMidpoint, int endMidpoint, int capPoints) {
        int n = bottom.length - 1;
        // The inner edges in order along the sleeve: rung 0 (when joined), diagonal 0, rung 1, ...
        List<int[]> inner = new ArrayList<>();
        List<Integer> mids = new ArrayList<>();
        if (startMidpoint >= 0) {
            inner.add(new int[] {bottom[0], top[0]});
            mids.add(startMidpoint);
        }
        for (int i = 0; i < n; i++) {
            inner.add(new int[] {bottom[i], top[i + 1]});
            mids.add(-1);
            if (i + 1 < n || endMidpoint >= 0) {
                inner.add(new int[] {bottom[i + 1], top[i + 1]});
                mids.add(i + 1 == n ? endMidpoint : -1);
            }
        }
        for (int k = 0; k < inner.size(); k++) {
            if (mids.get(k) < 0) {
                double[] a = at(inner.get(k)[0]), c = at(inner.get(k)[1]);
                mids.set(k, chordal((a[0] + c[0]) / 2, (a[1] + c[1]) / 2));
            }
        }
        for (int k = 0; k + 1 < inner.size(); k++) {
            int[] e0 = inner.get(k), e1 = inner.get(k + 1);
            int apex = e0[0] == e1[0] || e0[0] == e1[1] ? e0[0] : e0[1];
            int far0 = e0[0] + e0[1] - apex, far1 = e1[0] + e1[1] - apex;
            int m0 = mids.get(k), m1 = mids.get(k + 1);
            triangle(m0, apex, m1);
            triangle(far0, far1, m1);
            triangle(far0, m1, m0);
            axis(m0, m1);
        }
        if (startMidpoint < 0) {
            cap(mids.get(0), top[1], top[0], bottom[0], capPoints);
        }
        if (endMidpoint < 0) {
            cap(mids.get(mids.size() - 1), bottom[n - 1], bottom[n], top[n], capPoints);
        }
        return mids;
    }

    /** Fans about {@code centre} the polygon from, corner, a half-disk bulging beyond corner-to, to. */
    private void cap(int centre, int from, int corner, int to, int capPoints) {
        double[] c0 = at(corner), c1 = at(to), f = at(from);
        double mx = (c0[0] + c1[0]) / 2, my = (c0[1] + c1[1]) / 2;
        double rx = c0[0] - mx, ry = c0[1] - my;
        // Outward: away from the sleeve, i.e. away from the point 'from'.
        double ox = -ry, oy = rx;
        if (ox * (f[0] - mx) + oy * (f[1] - my) > 0) {
            ox = -ox;
            oy = -oy;
        }
        List<Integer> ring = new ArrayList<>();
        ring.add(from);
        ring.add(corner);
        for (int j = 1; j <= capPoints; j++) {
            double a = Math.PI * j / (capPoints + 1);
            ring.add(boundary(mx + rx * Math.cos(a) + ox * Math.sin(a), my + ry * Math.cos(a) + oy * Math.sin(a)));
        }
        ring.add(to);
        for (int j = 0; j + 1 < ring.size(); j++) {
            triangle(centre, ring.get(j), ring.get(j + 1));
        }
    }

    /** A straight sleeve {@code length} long and {@code width} wide cut into {@code cells}, capped at both ends. */
    static PlanarFigure straightSleeve(double length, double width, int cells, int capPoints) {
        FigureBuilder b = new FigureBuilder();
        int[] bottom = new int[cells + 1], top = new int[cells + 1];
        for (int i = 0; i <= cells; i++) {
            bottom[i] = b.boundary(length * i / cells, 0);
            top[i] = b.boundary(length * i / cells, width);
        }
        b.sleeve(bottom, top, -1, -1, capPoints);
        return b.build();
    }

    /**
     * A sleeve along a circular arc of radius {@code bend} (infinite: straight) whose half-width
     * varies as {@code halfWidth[i]} at station i, {@code spacing} apart.
     */
    static PlanarFigure bentSleeve(double spacing, double[] halfWidth, double bend, int capPoints) {
        FigureBuilder b = new FigureBuilder();
        int n = halfWidth.length - 1;
        int[] bottom = new int[n + 1], top = new int[n + 1];
        for (int i = 0; i <= n; i++) {
            double s = i * spacing;
            double cx, cy, nx, ny;
            if (Double.isInfinite(bend)) {
                cx = s;
                cy = 0;
                nx = 0;
                ny = 1;
            } else {
                double a = s / bend;
                cx = bend * Math.sin(a);
                cy = bend * (1 - Math.cos(a));
                nx = -Math.sin(a);
                ny = Math.cos(a);
            }
            bottom[i] = b.boundary(cx - halfWidth[i] * nx, cy - halfWidth[i] * ny);
            top[i] = b.boundary(cx + halfWidth[i] * nx, cy + halfWidth[i] * ny);
        }
        b.sleeve(bottom, top, -1, -1, capPoints);
        return b.build();
    }

    /**
     * A junction triangle with three sleeves of {@code cells[i]} cells leaving its sides: the
     * triangle split about its centroid (a chordal point joined to the midpoints of its sides).
     */
    static PlanarFigure threeArms(double side, double spacing, int[] cells, int capPoints) {
        FigureBuilder b = new FigureBuilder();
        int[] corner = new int[3];
        double[][] c = new double[3][];
        for (int i = 0; i < 3; i++) {
            double a = Math.PI / 2 + 2 * Math.PI * i / 3;
            c[i] = new double[] {side / Math.sqrt(3) * Math.cos(a), side / Math.sqrt(3) * Math.sin(a)};
            corner[i] = b.boundary(c[i][0], c[i][1]);
        }
        int centroid = b.chordal(0, 0);
        int[] mid = new int[3];
        for (int i = 0; i < 3; i++) {
            int j = (i + 1) % 3;
            mid[i] = b.chordal((c[i][0] + c[j][0]) / 2, (c[i][1] + c[j][1]) / 2);
            b.axis(centroid, mid[i]);
        }
        for (int i = 0; i < 3; i++) {
            int j = (i + 1) % 3;
            b.triangle(centroid, mid[i], corner[j]);
            b.triangle(centroid, corner[j], mid[j]);
            double mx = (c[i][0] + c[j][0]) / 2, my = (c[i][1] + c[j][1]) / 2;
            double len = Math.hypot(mx, my);
            double ox = mx / len, oy = my / len;
            int[] bottom = new int[cells[i] + 1], top = new int[cells[i] + 1];
            bottom[0] = corner[i];
            top[0] = corner[j];
            for (int k = 1; k <= cells[i]; k++) {
                bottom[k] = b.boundary(c[i][0] + k * spacing * ox, c[i][1] + k * spacing * oy);
                top[k] = b.boundary(c[j][0] + k * spacing * ox, c[j][1] + k * spacing * oy);
            }
            b.sleeve(bottom, top, mid[i], -1, capPoints);
        }
        return b.build();
    }
}
