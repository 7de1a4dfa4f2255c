package org.teddyx.geometry.poisson;

import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.mesh.TriangleMesh;

/**
 * The Poisson inflation of a stroke: f solving -Lap f = 4 inside it with f = 0 on it
 * ({@link PoissonSolver}) on an even triangulation of its inside ({@link PoissonDomain}); each
 * inner point raised to {@code elevation * sqrt(f)} and mirrored below, the stroke's points
 * shared by both halves at height 0. The figure is closed, its rim the stroke, and its frame the
 * chordal inflation's: x as drawn, y up (the sketchpad's y negated), z towards the viewer.
 */
public final class PoissonInflation {
    /** The source term: with 4, a disc of radius R gets f = R^2 - r^2 and so a sphere. */
    static final double SOURCE = 4;
    /** The lattice triangles each half aims at when no spacing is given. */
    static final int TARGET_TRIANGLES = 3000;

    private PoissonInflation() {}

    /** The figure of a validated stroke at the spacing {@link #spacing} derives from its area. */
    public static TriangleMesh inflate(Stroke polygon, double elevation) {
        return inflate(polygon, elevation, spacing(polygon));
    }

    /**
     * The figure of a validated stroke with its inside meshed at the given spacing.
     *
     * @throws IllegalArgumentException when the elevation or the spacing is not positive and finite
     */
    public static TriangleMesh inflate(Stroke polygon, double elevation, double spacing) {
        if (!(elevation > 0) || !Double.isFinite(elevation)) {
            throw new IllegalArgumentException("the elevation must be positive and finite, got " + elevation);
        }
        PoissonDomain domain = PoissonDomain.of(polygon, spacing);
        Triangulation t = domain.triangulation();
        int m = domain.boundaryPoints(), n = t.points().size(), inner = n - m;
        double[] f = PoissonSolver.solve(t, m, SOURCE);
        // Vertices: the stroke's points, the inner points above, the inner points below.
        double[] xyz = new double[3 * (m + 2 * inner)];
        List<Point2> pts = t.points();
        for (int i = 0; i < n; i++) {
            double h = i < m ? 0 : elevation * Math.sqrt(Math.max(0, f[i]));
            put(xyz, i, pts.get(i), h);
            if (i >= m) {
                put(xyz, i + inner, pts.get(i), -h);
            }
        }
        List<Triangle> tris = t.triangles();
        int[] out = new int[6 * tris.size()];
        int k = 0;
        for (Triangle tri : tris) {
            // Counter-clockwise in the stroke's y-down plane is clockwise once y is negated: the
            // upper half takes the triangle reversed to face +z, the lower half as it is.
            out[k++] = tri.a();
            out[k++] = tri.c();
            out[k++] = tri.b();
        }
        for (Triangle tri : tris) {
            out[k++] = below(tri.a(), m, inner);
            out[k++] = below(tri.b(), m, inner);
            out[k++] = below(tri.c(), m, inner);
        }
        return new TriangleMesh(xyz, out);
    }

    /** The most points the resampled stroke may have: a sliver of a stroke has a long rim and next to no area. */
    static final int MAX_RIM_POINTS = 1500;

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

    private static int below(int v, int m, int inner) {
        return v < m ? v : v + inner;
    }

    private static void put(double[] xyz, int v, Point2 p, double z) {
        xyz[3 * v] = p.x();
        xyz[3 * v + 1] = -p.y();
        xyz[3 * v + 2] = z;
    }
}
