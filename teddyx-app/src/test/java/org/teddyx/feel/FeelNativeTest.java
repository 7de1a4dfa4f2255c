package org.teddyx.feel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.haptics.ForceModel;
import org.teddyx.haptics.HapticSettings;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

/**
 * End to end through the real native servo thread: the simulated Falcon replays a hand pressing
 * into a sphere and sliding over it, and the recorded ticks show what the hand felt. The oracle
 * is the sphere's own geometry: its normal is the radial direction, its depth the distance inside
 * its radius.
 */
class FeelNativeTest {
    static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);
    static final double CURSOR = HapticSettings.DEFAULT_CURSOR_RADIUS;

    private record Felt(SessionRecording recording, FeelSnapshot pressed, FeelSnapshot last, TouchPath path, double sphereRadius) { }

    private static Felt feel(Path dir, ForceModel model, boolean homedAtStart, boolean homingGesture) throws Exception {
        ViewTransform view = ViewTransform.fit(SPHERE.bounds(), DeviceCapabilities.NOVINT_FALCON, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1},
                FeelSession.FIT_MARGIN);
        TouchPath path = TouchPath.plan(SPHERE, view, DeviceCapabilities.NOVINT_FALCON.workspace(), CURSOR, 0.6 * CURSOR, 2,
                homingGesture);
        Path track = dir.resolve("path.txt");
        path.writeTrajectory(track);
        SessionRecording recording = new SessionRecording(10_000);
        FeelSnapshot pressed = null;
        FeelSnapshot last;
        try (FeelSession session = FeelSession.open(DeviceKind.SIMULATED, (homedAtStart ? "" : "homed=0,") + "replay=" + track, model,
                recording)) {
            session.setFigure(SPHERE);
            session.start();
            double pressEnd = path.contactStart() + 0.3 * 2 / 2; // the middle of the press (0.15 of the 2 s)
            // Until the replay has run its whole path (in servo ticks' time, however slowly they
            // come on a loaded machine); the deadline only catches a loop that stopped.
            long deadline = System.nanoTime() + 60_000_000_000L;
            FeelSnapshot s = session.snapshot();
            while (s == null || s.seconds() < path.seconds() + 0.3) {
                assertTrue(System.nanoTime() < deadline, "the servo loop stopped at " + s);
                if (pressed == null && s != null && s.seconds() >= pressEnd) {
                    pressed = s;
                }
                Thread.sleep(2);
                s = session.snapshot();
            }
            last = session.snapshot();
            assertEquals(1.0 * view.scale(), session.view().scale(), 0);
        }
        return new Felt(recording, pressed, last, path, view.scale());
    }

    private static double norm(double x, double y, double z) {
        return Math.sqrt(x * x + y * y + z * z);
    }

    @Test
    void pressingIntoASphere_isFeltAlongItsNormalGrowingWithDepth_andNotAtAllInFreeSpace(@TempDir Path dir) throws Exception {
        for (ForceModel model : new ForceModel[] {ForceModel.THESIS, ForceModel.PROXY}) {
            Felt felt = feel(dir, model, true, false);
            SessionRecording r = felt.recording();
            // Depth bins of 0.5 mm from 0 to 3 mm along the descent onto the top of the sphere.
            double[] sum = new double[6];
            int[] count = new int[6];
            int free = 0, contact = 0;
            for (int i = 0; i < r.size(); i++) {
                double x = r.value(i, 1), y = r.value(i, 2), z = r.value(i, 3);
                double fx = r.value(i, 4), fy = r.value(i, 5), fz = r.value(i, 6);
                double depth = felt.sphereRadius() + CURSOR - norm(x, y, z);
                double f = norm(fx, fy, fz);
                if (depth < -0.0005) {
                    // None: the proxy trails the device by rounding (1e-11 N), nothing a hand could feel.
                    assertEquals(0, f, 1e-6, model + ": tick " + i + " is " + (-depth * 1000) + " mm clear of the sphere");
                    free++;
                    continue;
                }
                if (f > 0.2) {
                    contact++;
                    double cos = (fx * x + fy * y + fz * z) / (f * norm(x, y, z));
                    // Every tick, also those after a stall of the servo thread let the replayed
                    // device jump ahead: the proxy settles where the device is.
                    assertTrue(cos > Math.cos(Math.toRadians(10)), model + ": tick " + i + " force " + Math.toDegrees(Math.acos(cos))
                            + " degrees off the normal, " + (r.value(i, 0) - r.value(i - 1, 0)) * 1000 + " ms after the last tick");
                }
                boolean descending = i + 1 < r.size() && r.value(i + 1, 3) <= z && Math.abs(x) < 1e-9 && Math.abs(y) < 1e-9;
                int bin = (int) Math.floor(depth / 0.0005);
                if (descending && depth > 0 && bin < 6) {
                    sum[bin] += f;
                    count[bin]++;
                }
            }
            // How many ticks the path gets depends on how often the machine ran the loop: any.
            assertTrue(free > 0 && contact > 0, model + ": " + free + " free ticks, " + contact + " in contact");
            double previous = 0, max = DeviceCapabilities.NOVINT_FALCON.maxForce();
            int depthsFelt = 0;
            for (int b = 1; b < 6; b++) {
                // The press takes 50 ms per bin: a loop that stood still that long (the replayed
                // device runs on in the ticks it missed) leaves one empty, and the bins compared
                // are the ones the loop ran ticks in.
                if (count[b] == 0) {
                    continue;
                }
                depthsFelt++;
                double mean = sum[b] / count[b];
                // Deeper is harder, up to the device's maximum force, where it is clamped.
                assertTrue(previous >= max - 1e-9 ? mean >= max - 1e-9 : mean > previous, model + ": " + mean + " N at " + (b * 0.5) + "-" + (b * 0.5 + 0.5) + " mm after " + previous);
                previous = mean;
            }
            // Only a loop that stood still for most of the 250 ms press leaves fewer.
            assertTrue(depthsFelt >= 3, model + ": ticks at only " + depthsFelt + " of the depths 0.5-3 mm");
            assertTrue(felt.pressed().sending() && felt.pressed().forceZ() > 1, model + ": pressed: " + felt.pressed());
        }
    }

    @Test
    void anUnhomedFalcon_isSentNoForceWhatever_theCursorPresses_untilTheHomingGesture(@TempDir Path dir) throws Exception {
        Felt never = feel(dir, ForceModel.THESIS, false, false);
        for (int i = 0; i < never.recording().size(); i++) {
            assertEquals(0, norm(never.recording().value(i, 4), never.recording().value(i, 5), never.recording().value(i, 6)), 0,
                    "tick " + i);
        }
        assertFalse(never.pressed().sending());
        assertTrue(never.pressed().forceMagnitude() > 1, "computed all the same (and shown): " + never.pressed());
        assertEquals(DeviceReadiness.HOMING_PROMPT, never.pressed().readiness().prompt());

        Felt homed = feel(dir, ForceModel.THESIS, false, true);
        SessionRecording r = homed.recording();
        int firstForce = -1;
        for (int i = 0; i < r.size() && firstForce < 0; i++) {
            if (norm(r.value(i, 4), r.value(i, 5), r.value(i, 6)) > 0) {
                firstForce = i;
            }
        }
        assertTrue(firstForce > 0, "the homed Falcon felt the sphere");
        assertTrue(r.value(firstForce, 0) > TouchPath.HOMING_SECONDS - 0.3, "only after the gesture: " + r.value(firstForce, 0) + " s");
        assertTrue(homed.last().readiness().ready());
    }
}
