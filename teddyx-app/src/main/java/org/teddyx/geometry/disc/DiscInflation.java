package org.teddyx.geometry.disc;

import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.poisson.PoissonDomain;
import org.teddyx.geometry.poisson.PoissonInflation;
import org.teddyx.geometry.poisson.RaisedDomain;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.mesh.TriangleMesh;

/**
 * Teddy's round inflation from the stroke's own medial radius. Teddy raises each chordal point
 * by its distance to the stroke and stands a quarter ellipse on every edge from it to the
 * stroke: along a sleeve that is a round tube, but where the chordal axis wanders, as it does
 * in a disc (whose points are all on one circle, so any triangulation is Delaunay), the heights
 * and arcs follow its wanderings and a circle comes out several per cent off a sphere.
 *
 * <p>Here every point p inside is raised to {@code elevation * sqrt(d (2 rho - d))}, with d its
 * distance to the stroke and rho the radius of the largest disc inside the stroke touching it at
 * p's nearest point ({@link MedialRadius}): the height above p of the ball on that disc. For a
 * circle of radius R that is {@code sqrt(R^2 - r^2)}, a sphere; across a sleeve of half width w
 * it is a half circle, as in Teddy; on the chordal axis (d = rho) it is the elevation times the
 * distance to the stroke, Teddy's height there, with a level top. The radius is smoothed over the
 * inside first ({@link #RADIUS_SMOOTHING_ROUNDS}), and never taken below the distance. The inside is
 * the Poisson inflation's even domain ({@link PoissonDomain}), mirrored below ({@link RaisedDomain}).
 *
 * <p>In the thesis's elevation mode the figure keeps the thesis's lower proportions: the ball's
 * height is scaled by the ratio s of the thesis's measure to Teddy's at the chordal points
 * ({@link MeasureRatio}), spread over the inside from the nearest chordal point and smoothed as
 * the radius is, and across the stroke the profile is {@link #lowered lowered} to s times the ball.
 */
public final class DiscInflation {
    /**
     * Rounds of halving the medial radius towards its neighbours' mean. On 30 random blobs 20
     * took the beautified figure's dihedral p99 from 19.7-36.6 degrees to 9.6-12.5; 100
     * smoothed thin parts into their neighbours' radius and did worse (9.9-14.0).
     */
    static final int RADIUS_SMOOTHING_ROUNDS = 20;

    private DiscInflation() {}

    /**
     * Rounds of halving the thesis's measure ratio ({@link MeasureRatio}) towards its neighbours'
     * mean. It is taken from the nearest chordal point, so it is constant on each point's cell and
     * jumps between cells. On 30 random blobs 20 rounds gave a beautified dihedral p99 of
     * 11.8-13.8 degrees, 60 rounds 11.6-13.5 but spread the high ratios of the terminal fans
     * further, so that a sample stood 12 % above the thesis's heights along its axis (8 % with
     * 20); with the ratio unsmoothed five blobs were at 23.7-29.1.
     */
    static final int RATIO_SMOOTHING_ROUNDS = 20;

    /**
     * The figure of a flat figure's rim in the proportions of {@code mode}: Teddy's, the ball on the
     * medial disc; or the thesis's, that ball {@link #lowered lowered} by the smoothed ratio of the
     * thesis's measure to Teddy's at the chordal points ({@link MeasureRatio}), so the figure stands
     * as high as the thesis's on its axis, without the jumps from one chordal point to the next.
     */
    public static TriangleMesh inflate(PlanarFigure figure, double elevation, ElevationMode mode) {
        Stroke rim = PoissonInflation.rim(figure);
        return inflate(rim, elevation, PoissonInflation.spacing(rim), mode == ElevationMode.THESIS ? figure : null);
    }

    /**
     * The figure of a validated stroke (y up) with its inside meshed at {@code spacing}.
     *
     * @throws IllegalArgumentException when the elevation or the spacing is not positive and finite
     */
    public static TriangleMesh inflate(Stroke rim, double elevation, double spacing) {
        return inflate(rim, elevation, spacing, null);
    }

    /** The figure of {@code rim}, in the thesis's proportions at the chordal points of {@code thesis} unless it is null. */
    private static TriangleMesh inflate(Stroke rim, double elevation, double spacing, PlanarFigure thesis) {
        if (!(elevation > 0) || !Double.isFinite(elevation)) {
            throw new IllegalArgumentException("the elevation must be positive and finite, got " + elevation);
        }
        PoissonDomain domain = PoissonDomain.of(rim, spacing);
        Triangulation t = domain.triangulation();
        int m = domain.boundaryPoints(), n = t.points().size();
        // The domain's rim is the stroke with points put on its long edges: tell the stroke's own apart.
        boolean[] own = new boolean[m];
        for (int i = 0, next = 0; i < m && next < rim.size(); i++) {
            if (t.points().get(i).equals(rim.point(next))) {
                own[i] = true;
                next++;
            }
        }
        MedialRadius medial = MedialRadius.of(Stroke.of(t.points().subList(0, m)), own);
        MeasureRatio ratio = thesis == null ? null : MeasureRatio.of(thesis);
        double[] heights = new double[n];
        double[] at = new double[2];
        double[] dist = new double[n], rho = new double[n];
        for (int i = 0; i < n; i++) {
            if (i < m) {
                rho[i] = medial.radius(i);
                continue;
            }
            medial.at(t.points().get(i).x(), t.points().get(i).y(), at);
            dist[i] = at[0];
            rho[i] = at[1];
        }
        int[] tris = t.flatTriangles();
        // The radius is smoothed over the domain before it raises anything: it jumps across the
        // chordal axis, where the nearest stroke point changes side (a crease along the axis), and
        // at every small wiggle of the stroke. A circle's and a sleeve's radius is even already.
        smooth(rho, tris, RADIUS_SMOOTHING_ROUNDS);
        double[] scale = new double[n];
        if (ratio != null) {
            for (int i = 0; i < n; i++) {
                scale[i] = ratio.nearest(t.points().get(i).x(), t.points().get(i).y());
            }
            smooth(scale, tris, RATIO_SMOOTHING_ROUNDS);
        }
        for (int i = m; i < n; i++) {
            // Beyond the smoothed radius (at a junction, where the distance to the stroke peaks in a
            // cone) the height levels off at the radius instead of following that cone.
            double r = rho[i], d = Math.min(dist[i], r);
            heights[i] = ratio == null ? elevation * Math.sqrt(d * (2 * r - d)) : elevation * lowered(d, r, scale[i]);
        }
        return RaisedDomain.mirrored(t, m, heights);
    }

    /**
     * The ball's profile at distance {@code d} from the stroke (at most {@code r}) lowered to
     * {@code s} times its height, with the rim kept round:
     * {@code r sqrt(s^2 t (2 - t) + a t (1 - t)^3)}, t = d / r, a = 2 (sqrt(s) - s^2). The first
     * term alone is the quarter ellipse the thesis's arcs are, s r high: it meets the stroke with a
     * radius of curvature s^2 r, and there the remeshed figure bent most. The second makes that
     * radius sqrt(s) r, and vanishes with its first two derivatives at the top (t = 1), which stays
     * the ellipse's, level at s r with its curvature. On 30 random blobs a rim radius of s^2 r, s r
     * and sqrt(s) r gave a beautified dihedral p99 of 12.7-15.4, 11.8-13.8 and 11.8-13.8 degrees;
     * with s r a small carve on the side of a blob left a region sharper than the figure (18.5
     * degrees against 15.2), with sqrt(s) r not (14.1 and 14.1). A profile rounded by raising the
     * ellipse to a power instead ({@code s r sqrt(1 - (1 - t)^k)}, k above 2) had a flat top,
     * where a ridge along the chordal axis showed in the flat-shaded figures. For s below about
     * 0.51 the added term is held to what keeps the profile rising.
     */
    static double lowered(double d, double r, double s) {
        double t = d / r, u = 1 - t;
        // The square's slope is (1 - t) (2 s^2 + a (1 - t) (1 - 4 t)), and (1 - t) (1 - 4 t) is at least
        // -0.5625 on [0, 1]: with a <= 2 s^2 / 0.5625 the square never falls.
        double a = Math.min(2 * (Math.sqrt(s) - s * s), 2 * s * s / 0.5625);
        return r * Math.sqrt(s * s * t * (2 - t) + a * t * u * u * u);
    }

    /** {@code rounds} rounds of moving each value halfway to the mean of its neighbours' in {@code tris}. */
    private static void smooth(double[] values, int[] tris, int rounds) {
        int n = values.length;
        for (int round = 0; round < rounds; round++) {
            double[] sum = new double[n];
            int[] count = new int[n];
            for (int c = 0; c < tris.length; c++) {
                int u = tris[c], v = tris[c - c % 3 + (c % 3 + 1) % 3];
                sum[u] += values[v];
                count[u]++;
                sum[v] += values[u];
                count[v]++;
            }
            for (int i = 0; i < n; i++) {
                values[i] = 0.5 * values[i] + 0.5 * sum[i] / count[i];
            }
        }
    }
}
