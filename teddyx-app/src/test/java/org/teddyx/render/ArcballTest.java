package org.teddyx.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class ArcballTest {
    private static double[] randomUnit(Random r) {
        double[] v = {r.nextGaussian(), r.nextGaussian(), r.nextGaussian()};
        double l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        return new double[] {v[0] / l, v[1] / l, v[2] / l};
    }

    private static void assertRotation(double[] m) {
        double[] mtm = Arcball.multiply(transpose(m), m);
        assertArrayEquals(Camera.identityRotation(), mtm, 1e-9, "M^T M = I");
        double det = m[0] * (m[4] * m[8] - m[7] * m[5]) - m[3] * (m[1] * m[8] - m[7] * m[2]) + m[6] * (m[1] * m[5] - m[4] * m[2]);
        assertEquals(1, det, 1e-9, "a rotation, not a reflection");
    }

    private static double[] transpose(double[] m) {
        return new double[] {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
    }

    @Test
    void theGrabbedPointFollowsTheMouse() {
        Random r = new Random(7);
        for (int i = 0; i < 500; i++) {
            double[] from = randomUnit(r), to = randomUnit(r);
            double[] turn = Arcball.dragRotation(from, to);
            assertRotation(turn);
            assertArrayEquals(to, Arcball.apply(turn, from), 1e-9);
        }
    }

    @Test
    void theBallMapsTheWindowCentreToTheFrontAndTheRimToTheEquator() {
        assertArrayEquals(new double[] {0, 0, 1}, Arcball.pointOnBall(200, 100, 400, 200), 1e-12);
        // y down in the window is y up on the ball.
        assertArrayEquals(new double[] {0, 1, 0}, Arcball.pointOnBall(200, 0, 400, 200), 1e-12);
        assertArrayEquals(new double[] {1, 0, 0}, Arcball.pointOnBall(300, 100, 400, 200), 1e-12);
        double[] outside = Arcball.pointOnBall(390, 190, 400, 200);
        assertEquals(0, outside[2], 1e-12);
        assertEquals(1, Math.hypot(outside[0], outside[1]), 1e-12);
        assertTrue(outside[0] > 0 && outside[1] < 0, "down-right of the ball lands on its lower right rim");
    }

    @Test
    void draggingRightTurnsTheFrontOfTheFigureToTheRight() {
        double[] from = Arcball.pointOnBall(200, 200, 400, 400);
        double[] to = Arcball.pointOnBall(260, 200, 400, 400);
        double[] turn = Arcball.dragRotation(from, to);
        double[] front = Arcball.apply(turn, new double[] {0, 0, 1});
        assertTrue(front[0] > 0.2, "front moved right: " + front[0]);
        assertEquals(0, front[1], 1e-12, "a horizontal drag turns about the vertical axis only");
        // A drag there and back returns the figure to where it was.
        double[] back = Arcball.dragRotation(to, from);
        assertArrayEquals(Camera.identityRotation(), Arcball.multiply(back, turn), 1e-12);
    }

    @Test
    void noMovementIsNoTurn() {
        double[] p = Arcball.pointOnBall(123, 45, 400, 300);
        assertArrayEquals(Camera.identityRotation(), Arcball.dragRotation(p, p), 0);
    }

    @Test
    void orthonormalizeRepairsDriftAndKeepsRotations() {
        Random r = new Random(11);
        double[] m = Camera.identityRotation();
        // Thousands of small drags in single precision-like noise drift away from a rotation.
        for (int i = 0; i < 5000; i++) {
            double[] a = randomUnit(r);
            double[] b = randomUnit(r);
            double[] small = {a[0] + 0.01 * b[0], a[1] + 0.01 * b[1], a[2] + 0.01 * b[2]};
            double l = Math.sqrt(small[0] * small[0] + small[1] * small[1] + small[2] * small[2]);
            m = Arcball.multiply(Arcball.dragRotation(a, new double[] {small[0] / l, small[1] / l, small[2] / l}), m);
            for (int k = 0; k < 9; k++) {
                m[k] += 1e-7 * r.nextGaussian();
            }
        }
        double[] fixed = Arcball.orthonormalize(m);
        assertRotation(fixed);
        assertArrayEquals(m, fixed, 1e-4, "the repair is the nearby rotation, not another one");
    }

    @Test
    void viewPoseZoomStaysInRangeAndTurnsCompose() {
        ViewPose p = ViewPose.initial().zoomedBy(1e6);
        assertEquals(ViewPose.MAX_ZOOM, p.zoom());
        assertEquals(ViewPose.MIN_ZOOM, p.zoomedBy(1e-9).zoom());
        double[] quarter = Arcball.axisAngle(0, 1, 0, Math.PI / 2);
        ViewPose half = ViewPose.initial().turnedBy(quarter).turnedBy(quarter);
        assertArrayEquals(Arcball.axisAngle(0, 1, 0, Math.PI), half.rotation3(), 1e-12);
        assertThrows(IllegalArgumentException.class, () -> new ViewPose(Camera.identityRotation(), 0));
    }
}
