package org.teddyx.geometry.poisson;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.mesh.TriangleMesh;

/**
 * The Poisson inflation of a stroke: f solving -Lap f = 4 inside it with f = 0 on it
 * ({@link PoissonSolver}) on an even triangulation of its inside ({@link PoissonDomain}); each
 * inner point raised to {@code elevation * sqrt(f)} and mirrored below, the stroke's points
 * shared by both halves at height 0. The figure is closed, its rim the stroke, and its frame the
 * rim's own (x, y) with z towards the viewer: the pipeline hands it the flat figure's rim, already
 * y up, so nothing here turns it.
 */
public final class PoissonInflation {
    /** The source term: with 4, a disc of radius R gets f = R^2 - r^2 and so a sphere. */
    static final double SOURCE = 4;
    /** The lattice triangles each half aims at when no spacing is given. */
    static final int TARGET_TRIANGLES = 2400;

    private PoissonInflation() {}

    /** The figure of a validated stroke at the spacing {@link #spacing} derives from its area. */
    public static TriangleMesh inflate(Stroke polygon, double elevation) {
        return inflate(polygon, elevation, spacing(polygon));
    }

    /**
     * The figure of a flat figure's rim (its boundary points, in the flat figure's y-up frame,
     * where the figure keeps them): the same mesh the stroke would give, for callers that hold
     * the flat figure, as the pipeline's 3D half does.
     */
    public static TriangleMesh inflate(PlanarFigure figure, double elevation) {
        Stroke rim = rim(figure);
        return inflate(rim, elevation, spacing(rim));
    }

    /**
     * The rim of a flat figure as a polygon, walked along its rim edges (an edge between two
     * boundary points that only one triangle has), in the flat figure's frame.
     */
    public static Stroke rim(PlanarFigure figure) {
        int n = figure.pointCount();
        Map<Long, Integer> count = new HashMap<>();
        for (int t = 0; t < figure.triangleCount(); t++) {
            for (int i = 0; i < 3; i++) {
                int u = figure.corner(t, i), v = figure.corner(t, (i + 1) % 3);
                count.merge(key(Math.min(u, v), Math.max(u, v)), 1, Integer::sum);
            }
        }
        int[] next = new int[n];
        Arrays.fill(next, -1);
        int start = -1;
        for (int t = 0; t < figure.triangleCount(); t++) {
            for (int i = 0; i < 3; i++) {
                int u = figure.corner(t, i), v = figure.corner(t, (i + 1) % 3);
                if (!figure.isChordal(u) && !figure.isChordal(v) && count.get(key(Math.min(u, v), Math.max(u, v))) == 1) {
                    next[u] = v;
                    start = start < 0 ? u : Math.min(start, u);
                }
            }
        }
        List<Point2> points = new ArrayList<>();
        int p = start;
        do {
            points.add(new Point2(figure.x(p), figure.y(p)));
            p = next[p];
        } while (p != start && p >= 0 && points.size() <= n);
        if (p != start) {
            throw new IllegalArgumentException("the flat figure's rim is not one closed loop");
        }
        return Stroke.of(points);
    }

    private static long key(int a, int b) {
        return ((long) a << 32) | b;
    }

    /**
     * The figure of a validated polygon with its inside meshed at the given spacing, in the
     * polygon's own frame.
     *
     * @throws IllegalArgumentException when the elevation or the spacing is not positive and finite
     */
    public static TriangleMesh inflate(Stroke polygon, double elevation, double spacing) {
        if (!(elevation > 0) || !Double.isFinite(elevation)) {
            throw new IllegalArgumentException("the elevation must be positive and finite, got " + elevation);
        }
        PoissonDomain domain = PoissonDomain.of(polygon, spacing);
        Triangulation t = domain.triangulation();
        int m = domain.boundaryPoints(), n = t.points().size();
        double[] f = PoissonSolver.solve(t, m, SOURCE);
        double[] heights = new double[n];
        for (int i = m; i < n; i++) {
            heights[i] = elevation * Math.sqrt(Math.max(0, f[i]));
        }
        return RaisedDomain.mirrored(t, m, heights);
    }

    /** The most points the resampled stroke may have: a sliver of a stroke has a long rim and next to no area. */
    static final int MAX_RIM_POINTS = 1200;

    /**
     * The spacing that gives about {@link #TARGET_TRIANGLES} equilateral triangles over the
     * stroke's area, but no finer than cuts its rim into {@link #MAX_RIM_POINTS} pieces.
     */
    public static double spacing(Stroke polygon) {
        double twice = 0, perimeter = 0;
        int n = polygon.size();
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            twice += polygon.x(i) * polygon.y(j) - polygon.x(j) * polygon.y(i);
            perimeter += Math.hypot(polygon.x(j) - polygon.x(i), polygon.y(j) - polygon.y(i));
        }
        return Math.max(Math.sqrt(Math.abs(twice) / 2 / (Math.sqrt(3) / 4 * TARGET_TRIANGLES)), perimeter / MAX_RIM_POINTS);
    }
}
