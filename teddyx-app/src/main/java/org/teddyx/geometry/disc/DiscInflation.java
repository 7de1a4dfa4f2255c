package org.teddyx.geometry.disc;

import java.util.function.DoubleBinaryOperator;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.poisson.PoissonDomain;
import org.teddyx.geometry.poisson.PoissonInflation;
import org.teddyx.geometry.poisson.RaisedDomain;
import org.teddyx.geometry.remesh.SizeField;
import org.teddyx.geometry.stroke.CornerRounding;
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
 * <p>A figure closes to a point at a sharp corner of its stroke, and bends round a thin limb in a
 * few of the even domain's spacings: there no mesh of the figure's usual edge length is smooth.
 * So the stroke's sharp corners are rounded first, by at most {@link #CORNER_DEVIATION} of the
 * figure's size ({@link CornerRounding}); and where the radius the figure bends with is short, the
 * domain is graded to {@link MedialSizing#PER_RADIUS} of it, and the figure carries the same
 * lengths for the remesher ({@link Raised#sizing}). See docs/inflation.md for the measurements.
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
        return raise(figure, elevation, mode).mesh();
    }

    /**
     * The figure raised as {@link #inflate(PlanarFigure, double, ElevationMode)} does, with the
     * edge lengths its shape asks for ({@link MedialSizing}).
     */
    public static Raised raise(PlanarFigure figure, double elevation, ElevationMode mode) {
        Stroke drawn = PoissonInflation.rim(figure);
        Stroke rim = rounded(drawn, PoissonInflation.spacing(drawn));
        double spacing = PoissonInflation.spacing(rim);
        return inflate(rim, elevation, spacing, mode == ElevationMode.THESIS ? figure : null);
    }

    /** How far a sharp corner may be rounded, as a share of the figure's size (the larger side of its box). */
    static final double CORNER_DEVIATION = 0.02;
    /** The run over which a corner's turn is measured, as a share of the figure's size. */
    static final double CORNER_WINDOW = 0.05;

    /**
     * The narrowest corner arc worth making, in spacings of the domain: a needle's arc under it
     * would leave a stub the figure's edges cannot follow ({@link CornerRounding}). The closing
     * overshoot of a test stroke, a needle whose arc is 0.11 spacings, folded by 97-107 degrees
     * rounded and 44-49 left; the corpus's corners are the same with 0.12 as with none.
     */
    static final double CORNER_MIN_RADIUS = 0.12;

    /** The rim with its sharp corners rounded ({@link CornerRounding}), but for needles' under {@link #CORNER_MIN_RADIUS} spacings. */
    private static Stroke rounded(Stroke rim, double spacing) {
        double minX = Double.POSITIVE_INFINITY, maxX = Double.NEGATIVE_INFINITY, minY = minX, maxY = maxX;
        for (int i = 0; i < rim.size(); i++) {
            minX = Math.min(minX, rim.x(i));
            maxX = Math.max(maxX, rim.x(i));
            minY = Math.min(minY, rim.y(i));
            maxY = Math.max(maxY, rim.y(i));
        }
        double size = Math.max(maxX - minX, maxY - minY);
        return CornerRounding.rounded(rim, CORNER_DEVIATION * size, CORNER_WINDOW * size, CORNER_MIN_RADIUS * spacing);
    }

    /**
     * A figure raised from the medial radius, and the edge lengths its shape asks for.
     *
     * @param mesh the raised figure
     * @param sizing a fraction of the radius the figure bends with at each place
     */
    public record Raised(TriangleMesh mesh, SizeField sizing) {}

    /**
     * The figure of a validated stroke (y up) with its inside meshed at {@code spacing}.
     *
     * @throws IllegalArgumentException when the elevation or the spacing is not positive and finite
     */
    public static TriangleMesh inflate(Stroke rim, double elevation, double spacing) {
        return inflate(rim, elevation, spacing, null).mesh();
    }

    /** The figure of {@code rim}, in the thesis's proportions at the chordal points of {@code thesis} unless it is null. */
    private static Raised inflate(Stroke rim, double elevation, double spacing, PlanarFigure thesis) {
        if (!(elevation > 0) || !Double.isFinite(elevation)) {
            throw new IllegalArgumentException("the elevation must be positive and finite, got " + elevation);
        }
        MeasureRatio ratio = thesis == null ? null : MeasureRatio.of(thesis);
        PoissonDomain even = PoissonDomain.of(rim, spacing);
        Triangulation t = even.triangulation();
        int m = even.boundaryPoints(), n = t.points().size();
        // The domain's rim is the stroke with points put on its long edges: tell the stroke's own apart.
        Stroke domainRim = Stroke.of(t.points().subList(0, m));
        MedialRadius medial = MedialRadius.of(domainRim, ownPoints(domainRim, rim));
        double[] at = new double[2];
        double[] rho = new double[n];
        for (int i = 0; i < n; i++) {
            if (i < m) {
                rho[i] = medial.radius(i);
                continue;
            }
            medial.at(t.points().get(i).x(), t.points().get(i).y(), at);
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
        // Where the figure bends tighter than the even domain resolves (a thin limb, a rounded tip),
        // the figure is raised over a domain graded there, with the radius and the ratio smoothed on
        // the even one as above and carried over: rounds on a finer mesh would smooth over a shorter
        // distance and leave the crease along the axis.
        boolean graded = false;
        for (int i = 0; i < n && !graded; i++) {
            graded = wanted(rho[i], ratio == null ? 1 : scale[i]) < GRADING_TRIGGER * spacing;
        }
        if (graded) {
            DomainInterpolation carried = new DomainInterpolation(t.xs(), t.ys(), tris);
            DoubleBinaryOperator local = localSpacing(carried, rho, ratio == null ? null : scale, spacing);
            PoissonDomain fine = PoissonDomain.graded(rim, spacing, local);
            t = fine.triangulation();
            m = fine.boundaryPoints();
            n = t.points().size();
            double[] rhoG = new double[n], scaleG = new double[n];
            for (int i = 0; i < n; i++) {
                double x = t.points().get(i).x(), y = t.points().get(i).y();
                rhoG[i] = carried.at(rho, x, y);
                scaleG[i] = ratio == null ? 0 : carried.at(scale, x, y);
            }
            rho = rhoG;
            scale = scaleG;
        }
        double[] heights = new double[n];
        double[] px = new double[n], py = new double[n], wanted = new double[n];
        for (int i = 0; i < n; i++) {
            px[i] = t.points().get(i).x();
            py[i] = t.points().get(i).y();
            wanted[i] = wanted(rho[i], ratio == null ? 1 : scale[i]);
            if (i >= m) {
                // The distance to the stroke, whose domain rims (even and graded) lie on one polyline.
                medial.at(px[i], py[i], at);
                // Beyond the smoothed radius (at a junction, where the distance to the stroke peaks in a
                // cone) the height levels off at the radius instead of following that cone.
                double r = rho[i], d = Math.min(at[0], r);
                heights[i] = ratio == null ? elevation * Math.sqrt(d * (2 * r - d)) : elevation * lowered(d, r, scale[i]);
            }
        }
        return new Raised(RaisedDomain.mirrored(t, m, heights), graded ? MedialSizing.of(px, py, wanted) : null);
    }

    /**
     * The domain is graded, and the remesher sized, only where the figure asks for edges shorter
     * than this share of the spacing somewhere. A figure with no part thinner than that meets the
     * figure bounds with one length (the random blobs and the pen strokes: a short-lived bump of
     * the stroke asks for 0.6-0.9 of it), and grading costs about twice the time.
     */
    static final double GRADING_TRIGGER = 0.5;

    /** The edge length a point asks for: {@link MedialSizing#PER_RADIUS} of the radius the figure bends with there, sqrt(s) rho in the thesis's proportions (see lowered). */
    private static double wanted(double rho, double scale) {
        return MedialSizing.PER_RADIUS * rho * Math.sqrt(Math.min(1, scale));
    }

    /**
     * The shortest local spacing of the graded domain, as a share of the even one: a sharp tip's
     * medial radius goes to 0, and the domain need not be finer than the remesher's shortest edge.
     */
    static final double DOMAIN_MIN_RATIO = 0.2;

    /**
     * The local spacing of the graded domain: {@link MedialSizing#PER_RADIUS} of the radius the
     * figure bends with (the smoothed medial radius of the even domain, lowered to sqrt(s) of it
     * in the thesis's proportions), at least {@link #DOMAIN_MIN_RATIO} of {@code spacing}: the
     * figure the remesher projects onto must be as fine as the edges it asks for, or a thin limb's
     * edges lie flat on its few wide facets. The smoothed radius, not the stroke's own: a small
     * bump of the stroke has a small medial radius but no thin part behind it, and the figure's
     * heights follow the smoothed one.
     */
    private static DoubleBinaryOperator localSpacing(DomainInterpolation even, double[] rho, double[] scale, double spacing) {
        return (x, y) -> Math.max(DOMAIN_MIN_RATIO * spacing, wanted(even.at(rho, x, y), scale == null ? 1 : even.at(scale, x, y)));
    }

    /** Which of {@code resampled}'s points are {@code rim}'s own, in order (the rest were put on its edges). */
    private static boolean[] ownPoints(Stroke resampled, Stroke rim) {
        int m = resampled.size();
        boolean[] own = new boolean[m];
        for (int i = 0, next = 0; i < m && next < rim.size(); i++) {
            if (resampled.point(i).equals(rim.point(next))) {
                own[i] = true;
                next++;
            }
        }
        return own;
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
