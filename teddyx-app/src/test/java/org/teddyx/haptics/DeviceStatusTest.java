package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.falcon.HDAL;

/** The prompts follow the HDAL state bits, and a failure outranks everything. */
class DeviceStatusTest {
    @Test
    void anUnhomedFalconAsksToPullTheArmsOutAndPushThemBackIn() {
        DeviceStatus s = DeviceStatus.of(HDAL.HDAL_NOT_CALIBRATED, null);
        assertEquals(DeviceStatus.Kind.HOMING_NEEDED, s.kind());
        assertTrue(s.message().contains("pull its arms all the way out") && s.message().contains("blue"));
    }

    @Test
    void aFailureIsReportedWhateverTheStateSays() {
        DeviceStatus s = DeviceStatus.of(HDAL.HDAL_NOT_CALIBRATED, "the Falcon (USB bus 1 device 2) was unplugged");
        assertEquals(DeviceStatus.Kind.FAILED, s.kind());
        assertTrue(s.message().contains("unplugged"));
    }

    @Test
    void readyOnlyWhenRunningAndHomed() {
        assertEquals(DeviceStatus.Kind.READY, DeviceStatus.of(HDAL.HDAL_ISREADY, null).kind());
        assertEquals(DeviceStatus.Kind.NOT_STARTED, DeviceStatus.of(HDAL.HDAL_SERVO_NOT_STARTED, null).kind());
        assertEquals(DeviceStatus.Kind.NOT_STARTED, DeviceStatus.of(HDAL.HDAL_UNINITIALIZED, null).kind());
    }

    @Test
    void theSimulatedDeviceOpensReadyThroughASession() throws Exception {
        try (DeviceSession session = DeviceSession.open("simulated")) {
            long t0 = System.nanoTime();
            while (session.status().kind() != DeviceStatus.Kind.READY && System.nanoTime() - t0 < 5_000_000_000L) {
                Thread.sleep(5);
            }
            assertEquals(DeviceStatus.Kind.READY, session.status().kind());
            session.reconnect();
            assertEquals("simulated", session.name());
        }
    }
}
