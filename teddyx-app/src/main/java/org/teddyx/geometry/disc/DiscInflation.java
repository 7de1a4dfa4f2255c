package org.teddyx.geometry.disc;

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
 */
public final class DiscInflation {
    /**
     * Rounds of halving the medial radius towards its neighbours' mean. On 30 random blobs 20
     * took the beautified figure's dihedral p99 from 19.7-36.6 degrees to 9.6-12.5; 100
     * smoothed thin parts into their neighbours' radius and did worse (9.9-14.0).
     */
    static final int RADIUS_SMOOTHING_ROUNDS = 20;

    private DiscInflation() {}

    /** The figure of a flat figure's rim, in the flat figure's y-up frame. */
    public static TriangleMesh inflate(PlanarFigure figure, double elevation) {
        Stroke rim = PoissonInflation.rim(figure);
        return inflate(rim, elevation, PoissonInflation.spacing(rim));
    }

    /**
     * The figure of a validated stroke (y up) with its inside meshed at {@code spacing}.
     *
     * @throws IllegalArgumentException when the elevation or the spacing is not positive and finite
     */
    public static TriangleMesh inflate(Stroke rim, double elevation, double spacing) {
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
        for (int round = 0; round < RADIUS_SMOOTHING_ROUNDS; round++) {
            double[] sum = new double[n];
            int[] count = new int[n];
            for (int c = 0; c < tris.length; c++) {
                int u = tris[c], v = tris[c - c % 3 + (c % 3 + 1) % 3];
                sum[u] += rho[v];
                count[u]++;
                sum[v] += rho[u];
                count[v]++;
            }
            for (int i = 0; i < n; i++) {
                rho[i] = 0.5 * rho[i] + 0.5 * sum[i] / count[i];
            }
        }
        for (int i = m; i < n; i++) {
            // Beyond the smoothed radius (at a junction, where the distance to the stroke peaks in a
            // cone) the height levels off at the radius instead of following that cone.
            double r = rho[i], d = Math.min(dist[i], r);
            heights[i] = elevation * Math.sqrt(d * (2 * r - d));
        }
        return RaisedDomain.mirrored(t, m, heights);
    }
}
