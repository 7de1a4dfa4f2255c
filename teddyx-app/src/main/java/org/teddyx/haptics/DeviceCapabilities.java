package org.teddyx.haptics;

/**
 * What a haptic device can render, as one value (CHAI3D's habit) rather than constants scattered
 * through the force code. Units are SI in the device's own frame: x right, y up, z toward the user.
 *
 * @param maxForce the largest force the device may be commanded, N; every force is clamped to it
 * @param stiffness the stiffest spring the device renders stably, N/m
 * @param damping the contact damping, N s/m
 * @param workspaceHalfWidth half the edge of the cube the handle can reach, centred on the origin, m
 */
public record DeviceCapabilities(double maxForce, double stiffness, double damping, double workspaceHalfWidth) {
    /**
     * The Novint Falcon: about 2 lb (8.9 N) of force in a 4 inch (0.1 m) cube. Stiffness and
     * damping are conservative values for a stable 1 kHz penalty loop, not Novint figures.
     */
    public static final DeviceCapabilities NOVINT_FALCON = new DeviceCapabilities(8.9, 2000, 2.0, 0.05);

    public DeviceCapabilities {
        requirePositive("maxForce", maxForce);
        requirePositive("stiffness", stiffness);
        if (!(damping >= 0) || Double.isInfinite(damping)) {
            throw new IllegalArgumentException("damping must be finite and >= 0, got " + damping);
        }
        requirePositive("workspaceHalfWidth", workspaceHalfWidth);
    }

    private static void requirePositive(String name, double value) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(name + " must be finite and > 0, got " + value);
        }
    }
}
