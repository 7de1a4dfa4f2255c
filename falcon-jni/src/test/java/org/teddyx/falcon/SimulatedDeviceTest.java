package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The simulated Falcon through the HDAL functions: capabilities, physics, buttons, replay, errors. */
class SimulatedDeviceTest {

    @Test
    void capabilitiesAreTheFalconsAsOneValue() throws HdalException {
        try (HapticDevice device = HapticDevice.open("simulated")) {
            DeviceCapabilities caps = device.capabilities();
            assertEquals(DeviceCapabilities.falcon("TeddyX simulated Falcon"), caps);
            double[] workspace = new double[6];
            HDAL.hdlDeviceWorkspace(workspace);
            assertEquals(caps.workspace(), Workspace.of(workspace));
            assertEquals(HDAL.HDAL_SERVO_NOT_STARTED | HDAL.HDAL_NOT_CALIBRATED, device.state());
        }
    }

    @Test
    void aConstantForceAcceleratesTheEndEffectorAlongItAndTheWallStopsIt() throws Exception {
        try (HapticDevice device = HapticDevice.open("simulated:mass=0.1,damping=2")) {
            device.start();
            double[] push = {0.5, 0, -0.5};
            double[] p = new double[3];
            device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    device.setToolForce(push);
                    return HDAL.HDL_SERVOOP_CONTINUE;
                }
            }, false);
            Thread.sleep(100);
            device.toolPosition(p);
            assertTrue(p[0] > 0 && p[2] < 0 && p[1] == 0, () -> java.util.Arrays.toString(p));
            assertEquals(p[0], -p[2], 1e-12);
            Thread.sleep(600); // terminal speed 0.25 m/s: the 3 cm wall is reached within ~0.2 s
            device.toolPosition(p);
            assertArrayEquals(new double[] {0.03, 0, -0.03}, p, 1e-12);
            assertTrue(device.capabilities().workspace().contains(p[0], p[1], p[2]));
        }
    }

    @Test
    void forcesAboveTheMaximumAreScaledDownKeepingTheirDirection() throws Exception {
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            double[] push = {30, 40, 0};
            device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    device.setToolForce(push);
                    return HDAL.HDL_SERVOOP_EXIT;
                }
            }, true);
            Await.ticks(2);
            double[] written = new double[3];
            HdalExtensions.lastWrittenForce(written);
            assertArrayEquals(new double[] {8 * 0.6, 8 * 0.8, 0}, written, 1e-12);
        }
    }

    @Test
    void simulatedButtonsReachHdlToolButtons() throws Exception {
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            HdalExtensions.simulateButtons(HDAL.HDL_BUTTON_1 | HDAL.HDL_BUTTON_4);
            Await.ticks(2); // the buttons are read at a tick
            assertEquals(HDAL.HDL_BUTTON_1 | HDAL.HDL_BUTTON_4, device.toolButtons());
            boolean[] any = new boolean[1];
            HDAL.hdlToolButton(any);
            assertTrue(any[0]);
            HdalExtensions.simulateButtons(0);
            Await.ticks(2);
            HDAL.hdlToolButton(any);
            assertFalse(any[0]);
        }
    }

    @Test
    void replayFollowsTheRecordedTrajectory(@TempDir Path dir) throws Exception {
        Path track = dir.resolve("track, with comma.txt");
        Files.writeString(track, "# t x y z buttons\n0 0 0 0\n0.2 0.02 -0.01 0.005 2\n");
        try (HapticDevice device = HapticDevice.open("simulated:replay=" + track)) {
            device.start();
            Thread.sleep(400);
            double[] p = new double[3];
            device.toolPosition(p);
            assertArrayEquals(new double[] {0.02, -0.01, 0.005}, p, 1e-12);
            assertEquals(HDAL.HDL_BUTTON_2, device.toolButtons());
        }
    }

    /**
     * A simulated Falcon opened with {@code homed=0} reports {@code HDAL_NOT_CALIBRATED} until its
     * grip has been pulled all the way out (+z) and pushed back in, as the thesis's appendix asks
     * of a real one, and {@code HDAL_ISREADY} from then on.
     */
    @Test
    void anUnhomedSimulatedFalconIsReadyOnlyAfterTheHomingGesture(@TempDir Path dir) throws Exception {
        Path track = dir.resolve("homing.txt");
        Files.writeString(track, "0 0 0 0\n0.5 0 0 0\n1.0 0 0 0.03\n1.5 0 0 0.03\n1.8 0 0 -0.005\n");
        try (HapticDevice device = HapticDevice.open("simulated:homed=0,replay=" + track)) {
            device.start();
            Thread.sleep(200);
            assertEquals(HDAL.HDAL_NOT_CALIBRATED, device.state(), "still in the middle, never extended");
            Thread.sleep(1000);
            assertEquals(HDAL.HDAL_NOT_CALIBRATED, device.state(), "extended but not back in");
            // The trajectory is back in at 1.8 s of the device's ticks; a stalled loop gets there later.
            assertTrue(Await.until(() -> device.state() == HDAL.HDAL_ISREADY), "out and back in: homed, not " + device.state());
        }
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            Await.ticks(2);
            assertEquals(HDAL.HDAL_ISREADY, device.state(), "the default simulated Falcon starts homed");
        }
        HdalException bad = assertThrows(HdalException.class, () -> HapticDevice.open("simulated:homed=maybe"));
        assertTrue(bad.getMessage().contains("homed=maybe: expected 0 or 1"), bad.getMessage());
    }

    @Test
    void aBadTrajectoryLineIsReportedWithItsFileAndLine(@TempDir Path dir) throws Exception {
        Path track = dir.resolve("bad.txt");
        Files.writeString(track, "0 0 0 0\n\n0.1 0 0\n");
        HdalException e = assertThrows(HdalException.class, () -> HapticDevice.open("simulated:replay=" + track));
        assertEquals(HDAL.HDL_ERROR_INIT_FAILED, e.code());
        assertTrue(e.getMessage().contains(track + ":3: expected 't x y z [buttons]'"), e.getMessage());
        assertTrue(e.getMessage().contains("got '0.1 0 0'"), e.getMessage());
    }

    @Test
    void unknownDevicesAndMissingFalconsSayWhatIsMissing() {
        HdalException unknown = assertThrows(HdalException.class, () -> HapticDevice.open("phantom"));
        assertEquals(HDAL.HDL_INIT_DEVICE_NOT_CONNECTED, unknown.code());
        assertTrue(unknown.getMessage().startsWith("HDL_INIT_DEVICE_NOT_CONNECTED: "), unknown.getMessage());
        assertTrue(unknown.getMessage().contains("'phantom'"), unknown.getMessage());
        assertEquals(0, HDAL.hdlCountDevices());
        HdalException falcon = assertThrows(HdalException.class, () -> HapticDevice.openIndexed(0));
        assertEquals(HDAL.HDL_INIT_DEVICE_NOT_CONNECTED, falcon.code());
        HdalException option = assertThrows(HdalException.class, () -> HapticDevice.open("simulated:mass=heavy"));
        assertTrue(option.getMessage().contains("mass=heavy"), option.getMessage());
    }

    @Test
    void startingWithoutADeviceIsAServoStartError() {
        HDAL.hdlStart();
        assertEquals(HDAL.HDAL_UNINITIALIZED, HDAL.hdlGetState());
        assertEquals(HDAL.HDL_SERVO_START_ERROR, HDAL.hdlGetError());
    }

    @Test
    void shortOutArraysAreRejectedWithTheSizeNeeded() throws HdalException {
        try (HapticDevice device = HapticDevice.open("simulated")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> HDAL.hdlToolPosition(new double[2]));
            assertEquals("hdlToolPosition: needs a double[3], got a double[2]", e.getMessage());
            assertThrows(NullPointerException.class, () -> HDAL.hdlCreateServoOp(null, false));
            assertEquals(device.handle(), device.handle());
        }
    }

    @Test
    void theHdalVersionComesApartIntoTheLibrarysMajorMinorAndBuild() {
        drainErrors();
        long[] info = new long[1];
        assertTrue(HDAL.hdlGetVersion(HDAL.HDL_HDAL, info));
        // The oracle: the version Maven wrote into the jar's properties, e.g. "0.1.0".
        String[] parts = NativeLibrary.version().split("[.-]");
        assertEquals(Integer.parseInt(parts[0]), HDAL.HDL_MAJOR_VERSION(info[0]));
        assertEquals(Integer.parseInt(parts[1]), HDAL.HDL_MINOR_VERSION(info[0]));
        assertEquals(Long.parseLong(parts[2]), HDAL.HDL_BUILD_VERSION(info[0]));
        assertEquals(HDAL.HDL_NO_ERROR, HDAL.hdlGetError());
    }

    @Test
    void anHdlVersionAnswerIsThatAnswerInEveryField() {
        for (long answer : new long[] {HDAL.HDL_VERSION_INVALID, HDAL.HDL_VERSION_NOT_APPLICABLE, HDAL.HDL_VERSION_UNAVAILABLE}) {
            assertEquals(answer, HDAL.HDL_MAJOR_VERSION(answer));
            assertEquals(answer, HDAL.HDL_MINOR_VERSION(answer));
            assertEquals(answer, HDAL.HDL_BUILD_VERSION(answer));
        }
        assertEquals(HDAL.HDL_VERSION_INVALID, HDAL.HDL_MAJOR_VERSION(Long.MAX_VALUE));
        assertEquals(HDAL.HDL_VERSION_INVALID, HDAL.HDL_BUILD_VERSION(-4));
    }

    @Test
    void deviceVersionsAreTheCurrentDevicesAndTheSimulatedOneHasNone() throws HdalException {
        int[] requests = {HDAL.HDL_DEVICE, HDAL.HDL_DEVICE_SDK, HDAL.HDL_DEVICE_COMMS, HDAL.HDL_DEVICE_OS, HDAL.HDL_GRIP};
        long[] info = new long[1];
        drainErrors();
        for (int request : requests) {
            assertFalse(HDAL.hdlGetVersion(request, info)); // no device: no current device context
            assertEquals(HDAL.HDL_VERSION_INVALID, info[0]);
        }
        try (HapticDevice device = HapticDevice.open("simulated")) {
            for (int request : requests) {
                assertFalse(HDAL.hdlGetVersion(request, info));
                assertEquals(HDAL.HDL_VERSION_NOT_APPLICABLE, info[0], "request 0x" + Integer.toHexString(request));
            }
            assertFalse(HDAL.hdlGetVersion(0x99, info));
            assertEquals(HDAL.HDL_VERSION_INVALID, info[0]);
            assertEquals(HDAL.HDL_NO_ERROR, HDAL.hdlGetError());
            assertTrue(device.handle() >= 0);
        }
    }

    /** Empties the HDAL's error stack, which earlier tests may have left errors on. */
    private static void drainErrors() {
        while (HDAL.hdlGetError() != HDAL.HDL_NO_ERROR) {
            // popped
        }
    }

    @Test
    void orientationTimeAndModelFollowHdal() throws HdalException {
        try (HapticDevice device = HapticDevice.open("simulated")) {
            double[] orientation = new double[16];
            HDAL.hdlToolOrientation_SQ(orientation);
            assertArrayEquals(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, orientation);
            double t0 = HDAL.hdluGetSystemTime();
            assertTrue(HDAL.hdluGetSystemTime() >= t0);
            assertEquals(device.capabilities().model(), HDAL.hdlDeviceModel());
        }
    }

    @Test
    void workspaceTransformMapsTheHapticBoxOntoTheAppBox() {
        double[] haptic = {-0.03, -0.03, -0.03, 0.03, 0.03, 0.03};
        double[] app = {0, 0, -1, 2, 4, 1};
        double[] m = new double[16];
        HDAL.hdluGenerateHapticToAppWorkspaceTransform(haptic, app, false, m);
        // Each corner of the haptic box lands on the matching corner of the app box.
        for (int corner = 0; corner < 8; corner++) {
            double[] h = {haptic[(corner & 1) * 3], haptic[1 + ((corner >> 1) & 1) * 3], haptic[2 + ((corner >> 2) & 1) * 3]};
            double[] a = {app[(corner & 1) * 3], app[1 + ((corner >> 1) & 1) * 3], app[2 + ((corner >> 2) & 1) * 3]};
            for (int i = 0; i < 3; i++) {
                double mapped = m[i] * h[0] + m[4 + i] * h[1] + m[8 + i] * h[2] + m[12 + i];
                assertEquals(a[i], mapped, 1e-12);
            }
        }
        HDAL.hdluGenerateHapticToAppWorkspaceTransform(haptic, app, true, m);
        assertEquals(m[0], m[5]);
        assertEquals(m[5], m[10]);
        assertEquals(2 / 0.06, m[0], 1e-9); // the smallest ratio: x and z span 2
        assertEquals(2, m[13], 1e-12);      // centred: the haptic centre maps to the app centre
    }
}
