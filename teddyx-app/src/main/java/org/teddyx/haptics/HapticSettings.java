package org.teddyx.haptics;

import org.teddyx.falcon.DeviceCapabilities;

/**
 * How the Collider renders: the force model, the tool sphere (the cursor) and the device, whose
 * capabilities (as the device reports them) bound the spring, the damper and the force.
 *
 * @param model the contact-to-force model
 * @param cursorRadius the tool sphere's radius in the device frame, m
 * @param device the device's capabilities
 */
public record HapticSettings(ForceModel model, double cursorRadius, DeviceCapabilities device) {
    /** A 5 mm cursor: about a fingertip, a tenth of the Falcon's half-width. */
    public static final double DEFAULT_CURSOR_RADIUS = 0.005;
    /**
     * The contact damping, N s/m: light, for a stable 1 kHz penalty loop (the spring-damper also
     * bounds the damping force by the spring's), never more than the device renders.
     */
    public static final double CONTACT_DAMPING = 2.0;

    public HapticSettings {
        if (model == null || device == null) {
            throw new IllegalArgumentException("model and device are required");
        }
        if (!(cursorRadius > 0) || cursorRadius >= device.workspaceHalfWidth()) {
            throw new IllegalArgumentException("cursor radius must be > 0 and smaller than the workspace half-width "
                    + device.workspaceHalfWidth() + " m, got " + cursorRadius);
        }
    }

    /** The thesis's model with the default cursor on a Falcon. */
    public static HapticSettings defaults(ForceModel model) {
        return new HapticSettings(model, DEFAULT_CURSOR_RADIUS, DeviceCapabilities.NOVINT_FALCON);
    }

    /** The thesis's model with the default cursor on the device that reported {@code device}. */
    public static HapticSettings defaults(ForceModel model, DeviceCapabilities device) {
        return new HapticSettings(model, DEFAULT_CURSOR_RADIUS, device);
    }

    /**
     * The thesis's "stiffness parameter based on the size of the cursor": the spring that reaches
     * the device's maximum force when the cursor is pushed in by its whole radius, where its centre
     * meets the surface and a penalty force has lost its sense of outside; never stiffer than the
     * device renders stably.
     */
    public double stiffness() {
        return Math.min(device.maxStiffness(), device.maxForce() / cursorRadius);
    }

    /** The contact damping, N s/m: {@link #CONTACT_DAMPING}, or less if the device renders less. */
    public double damping() {
        return Math.min(CONTACT_DAMPING, device.maxDamping());
    }
}
