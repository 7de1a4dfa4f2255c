package org.teddyx.geometry.extrusion;

import java.util.Locale;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * A silhouette drawn after turning the figure, as Teddy's user draws it (Igarashi et al. 1999,
 * Section 4.3: the base ring is drawn, the view turned, then the part's outline drawn as seen
 * from the side), read as the silhouette {@link Extrusion} and {@link Digging} take: a stroke in
 * the base loop's own view whose ends lie on the loop.
 *
 * <p>In the turned view the stroke is the part's outline at its true size, in the plane of the
 * screen. Its two ends are matched to the points of the loop (lifted onto the figure's front)
 * they are drawn over, and the stroke is laid into the base's view about the segment between
 * them: along the segment its share of the drawn ends' distance is kept, so the ends land on the
 * loop, and across it its drawn distance, so the part stands out as far as drawn. Whether it goes
 * out of the figure or into it (Teddy's digging) is read from the turned view too: the side of
 * the ends the stroke is drawn on, against the direction the loop faces.
 */
public final class TurnedSilhouette {
    private TurnedSilhouette() {}

    /** How far, as a share of the loop's diameter, a drawn end may lie from the loop as the turned view shows it. */
    static final double NEAR = 0.25;
    /** The smallest angle between the turned line of sight and the loop's facing direction that shows the part from the side. */
    static final double MIN_SIDE_ANGLE_DEGREES = 15;

    /** The silhouette in the base's view (x..., y...), and whether it goes into the figure. */
    public record Reading(double[] xs, double[] ys, boolean inward) {}

    /**
     * Reads a silhouette drawn in a turned view.
     *
     * @param figure the figure in the base loop's view frame: the loop was drawn over its front, seen along z
     * @param baseX the loop's x in that frame
     * @param baseY the loop's y
     * @param silhouette the drawn stroke's points (x, y, z each) in the same frame, on the turned view's screen plane
     * @param sight the turned view's line of sight in the same frame (any length)
     * @throws InvalidExtrusionException when the loop misses the figure, the turned view shows the
     * loop face on, or an end of the stroke is drawn away from the loop
     */
    public static Reading read(TriangleMesh figure, double[] baseX, double[] baseY, double[] silhouette, double[] sight) {
        double[] d = unit(sight.clone());
        if (d == null || silhouette.length < 9) {
            throw new InvalidExtrusionException("the silhouette needs three distinct points (its two ends at the base and a tip)");
        }
        double[] loop = lift(figure, baseX, baseY);
        double[] facing = facing(loop);
        double side = Math.toDegrees(Math.asin(Math.min(1, Vec3.length(cross(facing, d)))));
        if (side < MIN_SIDE_ANGLE_DEGREES) {
            // Face on, from the front or (turned half round) from behind: either way the part's side is not seen.
            throw new InvalidExtrusionException(String.format(Locale.ROOT,
                    "the view shows the base loop face on, not the part from the side (the loop faces %.0f degrees from the "
                            + "line of sight, at least %.0f needed); turn the figure until the loop is seen edge on, or draw the "
                            + "silhouette in the loop's own view", side, MIN_SIDE_ANGLE_DEGREES));
        }
        int n = silhouette.length / 3;
        double diameter = diameter(loop);
        int first = nearest(loop, silhouette, 0, d, diameter, "first");
        int last = nearest(loop, silhouette, n - 1, d, diameter, "last");
        // The drawn stroke's own frame in the screen plane: e along its ends, f across them.
        double[] s0 = point(silhouette, 0), s1 = point(silhouette, n - 1);
        double[] e = unit(flatten(sub(s1, s0), d));
        if (e == null || first == last) {
            throw new InvalidExtrusionException("the silhouette's ends are drawn over one point of the base loop; "
                    + "they must span it, as the base seen from the side");
        }
        double[] f = cross(d, e);
        double chordDrawn = Vec3.length(flatten(sub(s1, s0), d));
        double[] mid = {0.5 * (s0[0] + s1[0]), 0.5 * (s0[1] + s1[1]), 0.5 * (s0[2] + s1[2])};
        double[] u = new double[n], w = new double[n];
        int tip = 0;
        for (int i = 0; i < n; i++) {
            double[] r = sub(point(silhouette, i), mid);
            u[i] = Vec3.dot(r, e);
            w[i] = Vec3.dot(r, f);
            if (Math.abs(w[i]) > Math.abs(w[tip])) {
                tip = i;
            }
        }
        boolean inward = w[tip] * Vec3.dot(f, facing) < 0;
        // Laid into the base's view about its ends on the loop.
        double ax = loop[3 * first], ay = loop[3 * first + 1], bx = loop[3 * last], by = loop[3 * last + 1];
        double chord = Math.hypot(bx - ax, by - ay);
        double ex = (bx - ax) / chord, ey = (by - ay) / chord;
        double mx = 0.5 * (ax + bx), my = 0.5 * (ay + by);
        // Across the segment towards the loop's inside for a cavity, away from it for a part,
        // so the stroke reads in the base's view as it would have been drawn there.
        double[] centre = centroid(loop);
        double towardsInside = (centre[0] - mx) * -ey + (centre[1] - my) * ex >= 0 ? 1 : -1;
        double across = (inward ? towardsInside : -towardsInside) * Math.signum(w[tip]);
        double[] xs = new double[n], ys = new double[n];
        for (int i = 0; i < n; i++) {
            double along = u[i] * chord / chordDrawn, out = across * w[i];
            xs[i] = mx + along * ex - out * ey;
            ys[i] = my + along * ey + out * ex;
        }
        xs[0] = ax;
        ys[0] = ay;
        xs[n - 1] = bx;
        ys[n - 1] = by;
        return new Reading(xs, ys, inward);
    }

    /**
     * The loop's points on the figure's front (x, y, z each), the figure seen along z; those over
     * no triangle are left out.
     *
     * @throws InvalidExtrusionException when fewer than three lie over the figure
     */
    public static double[] lift(TriangleMesh figure, double[] baseX, double[] baseY) {
        FigureShadow shadow = new FigureShadow(figure);
        double[] out = new double[3 * baseX.length];
        int k = 0;
        for (int i = 0; i < baseX.length; i++) {
            double z = shadow.sheetHeight(baseX[i], baseY[i], false);
            if (!Double.isNaN(z)) {
                out[3 * k] = baseX[i];
                out[3 * k + 1] = baseY[i];
                out[3 * k + 2] = z;
                k++;
            }
        }
        if (k < 3) {
            throw new InvalidExtrusionException("the base loop misses the figure: draw it over the figure's front");
        }
        return java.util.Arrays.copyOf(out, 3 * k);
    }

    /** The loop's facing direction: its area vector (Newell's), turned towards the base's viewer (+z). */
    private static double[] facing(double[] loop) {
        int n = loop.length / 3;
        double[] a = new double[3];
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double[] p = point(loop, i), q = point(loop, j);
            a[0] += (p[1] - q[1]) * (p[2] + q[2]);
            a[1] += (p[2] - q[2]) * (p[0] + q[0]);
            a[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
        if (a[2] < 0) {
            a[0] = -a[0];
            a[1] = -a[1];
            a[2] = -a[2];
        }
        double[] u = unit(a);
        return u == null ? new double[] {0, 0, 1} : u;
    }

    /** The loop point nearest end {@code i} of the stroke as the turned view shows them (along {@code d} flattened). */
    private static int nearest(double[] loop, double[] stroke, int i, double[] d, double diameter, String which) {
        double[] s = point(stroke, i);
        int best = -1;
        double bestDistance = Double.POSITIVE_INFINITY;
        for (int k = 0; k < loop.length / 3; k++) {
            double dist = Vec3.length(flatten(sub(point(loop, k), s), d));
            if (dist < bestDistance) {
                bestDistance = dist;
                best = k;
            }
        }
        if (bestDistance > NEAR * diameter) {
            throw new InvalidExtrusionException(String.format(Locale.ROOT,
                    "the silhouette must start and end at the base loop as this view shows it: its %s point is %.3g from it "
                            + "(at most %.3g)", which, bestDistance, NEAR * diameter));
        }
        return best;
    }

    private static double diameter(double[] loop) {
        double best = 0;
        for (int i = 0; i < loop.length / 3; i++) {
            for (int j = i + 1; j < loop.length / 3; j++) {
                best = Math.max(best, Vec3.length(sub(point(loop, i), point(loop, j))));
            }
        }
        return best;
    }

    private static double[] centroid(double[] loop) {
        double x = 0, y = 0;
        int n = loop.length / 3;
        for (int i = 0; i < n; i++) {
            x += loop[3 * i];
            y += loop[3 * i + 1];
        }
        return new double[] {x / n, y / n};
    }

    private static double[] point(double[] p, int i) {
        return new double[] {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    }

    private static double[] sub(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    /** {@code a} without its component along the unit {@code d}: as the view along d shows it. */
    private static double[] flatten(double[] a, double[] d) {
        double t = Vec3.dot(a, d);
        return new double[] {a[0] - t * d[0], a[1] - t * d[1], a[2] - t * d[2]};
    }

    private static double[] cross(double[] a, double[] b) {
        double[] out = new double[3];
        Vec3.cross(a, b, out);
        return out;
    }

    private static double[] unit(double[] a) {
        double len = Vec3.length(a);
        if (!(len > 0) || !Double.isFinite(len)) {
            return null;
        }
        return new double[] {a[0] / len, a[1] / len, a[2] / len};
    }
}
