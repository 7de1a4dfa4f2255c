package org.teddyx.falcon;

/**
 * What a haptic device can do, as one value (CHAI3D's habit) rather than constants scattered
 * through the force code: its model name, its workspace, and the largest force, stiffness and
 * damping it renders stably. The device reports it ({@link ServoLoop#capabilities()}); the force
 * code above the binding takes it from there. Units are SI in the device's own frame: x right,
 * y up, z toward the user.
 *
 * @param maxForce     the largest force the device may be commanded, N; every force is clamped to it
 * @param maxStiffness the stiffest spring the device renders stably, N/m
 * @param maxDamping   the most damping it renders stably, N s/m
 */
public record DeviceCapabilities(String model, Workspace workspace, double maxForce, double maxStiffness,
                                 double maxDamping) {
    /** The Novint Falcon as the simulated device and the stub loop report it. */
    public static final DeviceCapabilities NOVINT_FALCON = falcon("Novint Falcon");

    public DeviceCapabilities {
        if (model == null || workspace == null) {
            throw new IllegalArgumentException("a device needs a model name and a workspace");
        }
        requirePositive("maxForce", maxForce);
        requirePositive("maxStiffness", maxStiffness);
        if (!(maxDamping >= 0) || Double.isInfinite(maxDamping)) {
            throw new IllegalArgumentException("maxDamping must be finite and >= 0, got " + maxDamping);
        }
        if (!(workspace.halfWidth() > 0)) {
            throw new IllegalArgumentException("the workspace of " + model + " is empty: " + workspace);
        }
    }

    /** The Novint Falcon's, as CHAI3D rates it, with its roughly 6 cm cube of workspace. */
    public static DeviceCapabilities falcon(String model) {
        return new DeviceCapabilities(model, new Workspace(-0.03, -0.03, -0.03, 0.03, 0.03, 0.03), 8, 3000, 20);
    }

    /** Half the shortest edge of the workspace box: the radius of the largest ball it holds, m. */
    public double workspaceHalfWidth() {
        return workspace.halfWidth();
    }

    private static void requirePositive(String name, double value) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(name + " must be finite and > 0, got " + value);
        }
    }
}
