package org.teddyx.geometry.poisson;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleBinaryOperator;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangulation;

class GradedDomainTest {
    private static final double SPACING = 4;

    @Test
    void whereTheLocalSpacingIsNeverFiner_theGradedDomainIsTheEvenOne_pointForPoint() {
        Stroke star = star();
        Triangulation even = PoissonDomain.of(star, SPACING).triangulation();
        Triangulation graded = PoissonDomain.graded(star, SPACING, (x, y) -> 0.95 * SPACING).triangulation();
        assertEquals(even.points(), graded.points());
        assertEquals(even.triangles(), graded.triangles());
    }

    @Test
    void nearATip_theDomainIsAsFineAsAsked_andItsTrianglesStayWellShaped() {
        Stroke star = star();
        // A fifth of the spacing at the top tip (0, 100), growing to the full spacing 40 away.
        DoubleBinaryOperator local = (x, y) -> SPACING * Math.max(0.2, Math.min(1, Math.hypot(x, y - 100) / 40));
        PoissonDomain domain = PoissonDomain.graded(star, SPACING, local);
        Triangulation t = domain.triangulation();
        double[] x = t.xs(), y = t.ys();
        int[] tris = t.flatTriangles();
        int nearTip = 0, thin = 0;
        double smallest = 180;
        for (int c = 0; c < tris.length; c += 3) {
            int a = tris[c], b = tris[c + 1], d = tris[c + 2];
            double cx = (x[a] + x[b] + x[d]) / 3, cy = (y[a] + y[b] + y[d]) / 3;
            double longest = Math.max(Math.hypot(x[b] - x[a], y[b] - y[a]), Math.max(Math.hypot(x[d] - x[b], y[d] - y[b]), Math.hypot(x[a] - x[d], y[a] - y[d])));
            double wanted = local.applyAsDouble(cx, cy);
            if (wanted < 0.5 * SPACING) {
                nearTip++;
                // The relaxation after the refinement moves the inner points by a share of an edge.
                assertTrue(longest <= 2 * wanted, "a triangle " + longest + " long where " + wanted + " was asked at " + cx + ", " + cy);
            }
            smallest = Math.min(smallest, smallestAngle(x, y, a, b, d));
            thin += smallestAngle(x, y, a, b, d) < 10 ? 1 : 0;
        }
        assertTrue(nearTip > 50, "triangles near the tip: " + nearTip);
        // The even domain's rim rings make thin triangles by design (the square root's steps at the
        // rim); the grading makes none thinner, and no greater share of them.
        Triangulation even = PoissonDomain.of(star, SPACING).triangulation();
        double[] ex = even.xs(), ey = even.ys();
        int[] et = even.flatTriangles();
        double evenSmallest = 180;
        int evenThin = 0;
        for (int c = 0; c < et.length; c += 3) {
            double angle = smallestAngle(ex, ey, et[c], et[c + 1], et[c + 2]);
            evenSmallest = Math.min(evenSmallest, angle);
            evenThin += angle < 10 ? 1 : 0;
        }
        assertTrue(smallest >= evenSmallest - 1e-9, "smallest angle " + smallest + " against " + evenSmallest);
        assertTrue((double) thin / (tris.length / 3) <= (double) evenThin / (et.length / 3), thin + " thin against " + evenThin);
        assertTrue(tris.length / 3 > et.length / 3 + 50);
    }

    private static double smallestAngle(double[] x, double[] y, int a, int b, int c) {
        int[] v = {a, b, c};
        double least = 180;
        for (int k = 0; k < 3; k++) {
            int p = v[k], q = v[(k + 1) % 3], r = v[(k + 2) % 3];
            double ux = x[q] - x[p], uy = y[q] - y[p], wx = x[r] - x[p], wy = y[r] - y[p];
            least = Math.min(least, Math.toDegrees(Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy))));
        }
        return least;
    }

    /** A five-pointed star, outer radius 100, inner 45, with its top tip at (0, 100). */
    private static Stroke star() {
        List<Point2> pts = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            double a = Math.PI / 2 + Math.PI * i / 5, r = i % 2 == 0 ? 100 : 45;
            pts.add(new Point2(r * Math.cos(a), r * Math.sin(a)));
        }
        return Stroke.of(pts);
    }
}
