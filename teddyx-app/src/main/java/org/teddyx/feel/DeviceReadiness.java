package org.teddyx.feel;

import org.teddyx.falcon.HDAL;

/**
 * Whether the device may be sent force, from its HDAL state ({@code hdlGetState} bits), and the
 * prompt that tells the user what to do when it may not: above all the Falcon's homing (thesis
 * appendix, "Running and Using TeddyX": the Falcon lights red until its arms are extended all the
 * way outward and pushed back in, then blue).
 */
public record DeviceReadiness(boolean ready, String prompt) {
    /** The homing prompt, in the thesis appendix's words. */
    public static final String HOMING_PROMPT = "Home the Falcon: extend its arms all the way outward, then push them"
            + " back in (its light turns from red to blue). No force is sent until it is homed.";

    /** The readiness of a device in HDAL state {@code state}. */
    public static DeviceReadiness of(int state) {
        return of(state, null);
    }

    /**
     * The readiness of a device in HDAL state {@code state} that has failed for {@code failure}
     * (unplugged, stalled, sending garbage; {@code null} while it works): a failure outranks every
     * state, and the device gets zero force until it is opened again.
     */
    public static DeviceReadiness of(int state, String failure) {
        if (failure != null) {
            return new DeviceReadiness(false, "The haptic device failed: " + failure
                    + ". No force is sent; choose it again in the Device menu to reconnect.");
        }
        if (state == HDAL.HDAL_ISREADY) {
            return new DeviceReadiness(true, "");
        }
        if ((state & HDAL.HDAL_UNINITIALIZED) != 0) {
            return new DeviceReadiness(false, "The haptic device is closed (HDAL_UNINITIALIZED); no force is sent.");
        }
        if ((state & HDAL.HDAL_SERVO_NOT_STARTED) != 0) {
            return new DeviceReadiness(false, "The servo loop is not running (HDAL_SERVO_NOT_STARTED); no force is sent.");
        }
        if ((state & HDAL.HDAL_NOT_CALIBRATED) != 0) {
            return new DeviceReadiness(false, HOMING_PROMPT);
        }
        return new DeviceReadiness(false, String.format("The haptic device is not ready (HDAL state 0x%x); no force is sent.",
                state));
    }
}
