package org.teddyx.haptics;

import org.teddyx.falcon.HDAL;

/**
 * What the user needs to know about the haptic device, from its HDAL state and failure: whether to
 * home it (the thesis's appendix: the Falcon lights red until its arms have been pulled all the way
 * out and pushed back in, then blue), and whether it failed and needs reconnecting.
 */
public record DeviceStatus(Kind kind, String message) {
    /** The states the application reacts to. */
    public enum Kind { READY, HOMING_NEEDED, NOT_STARTED, FAILED }

    /** The prompt the Falcon's homing asks for. */
    public static final String HOMING_PROMPT = "Home the Falcon: pull its arms all the way out, then push them back in."
            + " Its light turns from red to blue when it is homed.";

    /** The status for an HDAL state ({@code hdlGetState} bits) and failure ({@code null} while the device works). */
    public static DeviceStatus of(int state, String failure) {
        if (failure != null) {
            return new DeviceStatus(Kind.FAILED, "The haptic device failed: " + failure);
        }
        if ((state & HDAL.HDAL_UNINITIALIZED) != 0 || (state & HDAL.HDAL_SERVO_NOT_STARTED) != 0) {
            return new DeviceStatus(Kind.NOT_STARTED, "The haptic device is not running.");
        }
        if ((state & HDAL.HDAL_NOT_CALIBRATED) != 0) {
            return new DeviceStatus(Kind.HOMING_NEEDED, HOMING_PROMPT);
        }
        return new DeviceStatus(Kind.READY, "The haptic device is ready.");
    }
}
