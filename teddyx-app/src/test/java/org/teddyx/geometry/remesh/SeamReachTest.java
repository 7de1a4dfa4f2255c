package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.geometry.cutting.Cut;
import org.teddyx.geometry.cutting.CutSide;
import org.teddyx.geometry.cutting.Cutting;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

class SeamReachTest {
    private static final TriangleMesh BALL = Icosphere.create(4, 1.0);

    /** The rim of a unit ball's sharp cut: its vertices on both the cut face and the ball. */
    private static boolean[] rim(Cut cut) {
        TriangleMesh m = cut.mesh();
        int first = m.triangleCount() - cut.faceTriangles();
        boolean[] onFace = new boolean[m.vertexCount()], onBall = new boolean[m.vertexCount()];
        for (int t = 0; t < m.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                (t >= first ? onFace : onBall)[m.corner(t, k)] = true;
            }
        }
        boolean[] rim = new boolean[m.vertexCount()];
        for (int v = 0; v < rim.length; v++) {
            rim[v] = onFace[v] && onBall[v];
        }
        return rim;
    }

    private static Cut capBeyond(double at) {
        // Heading up the y axis, the right is +x.
        return Cutting.cut(BALL, new double[] {at, at}, new double[] {-1, 1}, CutSide.RIGHT, false);
    }

    @Test
    void aCreaseSharperThanARightAngleReachesAsFarAsTheTangentOfHalfItsTurn() {
        // Cut along x = 0.5, the cap beyond: the flat face (normal -x) meets the ball (normal
        // (0.5, ...) at the rim) at a turn of acos(-0.5) = 120 degrees, so tan(60) of the narrow reach.
        Cut cap = capBeyond(0.5);
        boolean[] rim = rim(cap);
        SeamReach reach = SeamReach.of(cap.mesh(), rim, 1, 10);
        int seen = 0;
        for (int v = 0; v < rim.length; v++) {
            if (rim[v]) {
                assertEquals(Math.tan(Math.toRadians(60)), reach.reach(v), 0.15 * Math.tan(Math.toRadians(60)), "rim vertex " + v);
                seen++;
            }
        }
        assertTrue(seen > 20, seen + " rim vertices");
    }

    @Test
    void aRightAngleOrLessReachesTheNarrowBandAndNoMore() {
        // Cut through the middle the face meets the ball at 90 degrees; a flatter crease (the cap
        // kept on the other side, x < 0.5: 60 degrees) also reaches the narrow band.
        for (Cut cut : new Cut[] {capBeyond(0), Cutting.cut(BALL, new double[] {0.5, 0.5}, new double[] {1, -1}, CutSide.RIGHT, false)}) {
            boolean[] rim = rim(cut);
            SeamReach reach = SeamReach.of(cut.mesh(), rim, 1, 10);
            for (int v = 0; v < rim.length; v++) {
                if (rim[v]) {
                    assertEquals(1, reach.reach(v), 0.06, "rim vertex " + v);
                }
            }
        }
    }

    @Test
    void theShareAlongTheSurfaceIsTheDistanceFromTheRimOverItsReach() {
        // On the half ball (reach 0.3 all round the great circle at x = 0), a vertex's share is
        // its distance along the sphere from the circle over the reach: asin(x) / 0.3 for x > 0.
        Cut half = capBeyond(0);
        boolean[] rim = rim(half);
        SeamReach reach = SeamReach.of(half.mesh(), rim, 0.3, 0.3);
        double[] share = reach.shares(half.mesh(), rim, 2);
        TriangleMesh m = half.mesh();
        for (int v = 0; v < m.vertexCount(); v++) {
            double x = m.x(v);
            if (x > 0.05 && x < 0.5 && Math.abs(Math.hypot(x, Math.hypot(m.y(v), m.z(v))) - 1) < 1e-9) {
                double along = Math.asin(x) / 0.3;
                // A path over the edges is longer than the geodesic, by at most about a tenth on an icosphere.
                assertTrue(share[v] >= along * 0.999 && share[v] < along * 1.15, "vertex " + v + ": share " + share[v] + ", geodesic " + along);
            }
        }
    }
}
