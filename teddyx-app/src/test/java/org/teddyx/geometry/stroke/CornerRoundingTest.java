package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;

class CornerRoundingTest {
    private static final double SIZE = 200;
    private static final double DEVIATION = 0.02 * SIZE, WINDOW = 0.05 * SIZE;

    @Test
    void aStarsTenCornersBecomeArcs_noPointTurnsSharply_andNoPointMovesFurtherThanTheDeviation() {
        Stroke star = star(5, 100, 40);
        Stroke round = CornerRounding.rounded(star, DEVIATION, WINDOW);
        assertTrue(StrokeValidator.isValid(round));
        // Every turn from one edge to the next is an arc's step now, not a corner's.
        assertTrue(largestTurn(round) < Math.toRadians(15), "largest turn " + Math.toDegrees(largestTurn(round)));
        assertTrue(largestTurn(star) > Math.toRadians(60));
        // Hausdorff distance both ways, measured against the polygons' edges.
        for (int i = 0; i < round.size(); i++) {
            assertTrue(distance(round.point(i), star) <= DEVIATION + 1e-9, "rounded point " + i + " off by " + distance(round.point(i), star));
        }
        for (int i = 0; i < star.size(); i++) {
            double off = distance(star.point(i), round);
            assertTrue(off <= DEVIATION + 1e-9, "corner " + i + " is " + off + " from the rounded stroke");
            // A corner is rounded, not kept: its apex lies off the rounded stroke, a share of the allowance.
            assertTrue(off > 0.5 * DEVIATION, "corner " + i + " kept (" + off + ")");
        }
    }

    @Test
    void aPenSquaresCornersSpreadOverSeveralPoints_areRoundedWhereTheyAre_andItsSidesStayAsDrawn() {
        // A square sampled every 2 units, its corners cut by a few short edges as a pen draws them.
        List<Point2> pts = new ArrayList<>();
        Random random = new Random(3);
        double[][] corners = {{0, 0}, {SIZE, 0}, {SIZE, SIZE}, {0, SIZE}};
        for (int c = 0; c < 4; c++) {
            double[] a = corners[c], b = corners[(c + 1) % 4];
            for (double t = 0.01; t < 0.995; t += 0.01) {
                double wobble = 0.05 * (random.nextDouble() - 0.5);
                pts.add(new Point2(a[0] + t * (b[0] - a[0]) + wobble, a[1] + t * (b[1] - a[1]) + wobble));
            }
        }
        Stroke square = Stroke.of(pts);
        Stroke round = CornerRounding.rounded(square, DEVIATION, WINDOW);
        assertTrue(largestTurn(round) < Math.toRadians(15), "largest turn " + Math.toDegrees(largestTurn(round)));
        // The middle of each side is the pen's own points.
        int kept = 0;
        for (int i = 0; i < square.size(); i++) {
            Point2 p = square.point(i);
            double fromCorner = Double.POSITIVE_INFINITY;
            for (double[] c : corners) {
                fromCorner = Math.min(fromCorner, Math.hypot(p.x() - c[0], p.y() - c[1]));
            }
            if (fromCorner > 2 * WINDOW) {
                assertEquals(0, distanceToPoints(p, round), 0, "point " + i + " moved");
                kept++;
            }
        }
        assertTrue(kept > 300);
        for (int i = 0; i < round.size(); i++) {
            assertTrue(distance(round.point(i), square) <= DEVIATION + 1e-9);
        }
    }

    @Test
    void aSmoothStrokeHasNoCornerToRound() {
        List<Point2> pts = new ArrayList<>();
        for (int i = 0; i < 200; i++) {
            double a = 2 * Math.PI * i / 200;
            pts.add(new Point2(100 * Math.cos(a), 60 * Math.sin(a)));
        }
        Stroke ellipse = Stroke.of(pts);
        assertSame(ellipse, CornerRounding.rounded(ellipse, DEVIATION, WINDOW));
    }

    @Test
    void aThinLimbsEndIsNoCorner_theStrokeDoublesBackWithinTheWindow() {
        // A strip 4 wide and 150 long: its ends turn half round within the window, its corners do not
        // reach the allowance, and nothing crosses.
        Stroke strip = Stroke.of(List.of(new Point2(0, 0), new Point2(150, 0), new Point2(150, 4), new Point2(0, 4)));
        Stroke round = CornerRounding.rounded(strip, DEVIATION, WINDOW);
        assertTrue(StrokeValidator.isValid(round));
        for (int i = 0; i < round.size(); i++) {
            assertTrue(distance(round.point(i), strip) <= DEVIATION + 1e-9);
        }
    }

    @Test
    void aNeedlesCornerIsLeftAsDrawn_whenItsArcWouldBeNarrowerThanAsked() {
        // A square with a needle 40 long and 12 wide at its base on its top side: the needle's tip
        // turns by 163 degrees, and its arc would have a radius of 0.7.
        Stroke needle = Stroke.of(List.of(new Point2(0, 0), new Point2(100, 0), new Point2(100, 100), new Point2(56, 100),
                new Point2(50, 140), new Point2(44, 100), new Point2(0, 100)));
        Stroke round = CornerRounding.rounded(needle, DEVIATION, WINDOW, 0);
        Stroke kept = CornerRounding.rounded(needle, DEVIATION, WINDOW, 1);
        assertTrue(distanceToPoints(new Point2(50, 140), round) > 0.5 * DEVIATION, "the needle's tip is rounded off without a floor");
        assertEquals(0, distanceToPoints(new Point2(50, 140), kept), 0, "the needle's tip stays with a floor of 1");
        // The square's own corners are rounded either way.
        assertTrue(distanceToPoints(new Point2(100, 0), kept) > 0.5 * DEVIATION);
    }

    /** A star of n points, outer radius R and inner r, counter-clockwise. */
    static Stroke star(int n, double outer, double inner) {
        List<Point2> pts = new ArrayList<>();
        for (int i = 0; i < 2 * n; i++) {
            double a = Math.PI / 2 + Math.PI * i / n, r = i % 2 == 0 ? outer : inner;
            pts.add(new Point2(r * Math.cos(a), r * Math.sin(a)));
        }
        return Stroke.of(pts);
    }

    private static double largestTurn(Stroke s) {
        double most = 0;
        int n = s.size();
        for (int i = 0; i < n; i++) {
            Point2 a = s.point((i + n - 1) % n), b = s.point(i), c = s.point((i + 1) % n);
            double ux = b.x() - a.x(), uy = b.y() - a.y(), vx = c.x() - b.x(), vy = c.y() - b.y();
            most = Math.max(most, Math.abs(Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)));
        }
        return most;
    }

    private static double distance(Point2 p, Stroke s) {
        double best = Double.POSITIVE_INFINITY;
        int n = s.size();
        for (int i = 0; i < n; i++) {
            Point2 a = s.point(i), b = s.point((i + 1) % n);
            double dx = b.x() - a.x(), dy = b.y() - a.y(), len2 = dx * dx + dy * dy;
            double t = len2 > 0 ? Math.max(0, Math.min(1, ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2)) : 0;
            best = Math.min(best, Math.hypot(a.x() + t * dx - p.x(), a.y() + t * dy - p.y()));
        }
        return best;
    }

    private static double distanceToPoints(Point2 p, Stroke s) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < s.size(); i++) {
            best = Math.min(best, Math.hypot(s.x(i) - p.x(), s.y(i) - p.y()));
        }
        return best;
    }
}
