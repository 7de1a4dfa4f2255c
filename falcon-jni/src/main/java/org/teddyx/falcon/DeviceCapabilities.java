package org.teddyx.falcon;

/**
 * What a haptic device can do, as one value (CHAI3D's habit): its model name, workspace, and the
 * largest force, stiffness and damping it renders stably.
 *
 * @param maxForce     newtons
 * @param maxStiffness newtons per metre
 * @param maxDamping   newton seconds per metre
 */
public record DeviceCapabilities(String model, Workspace workspace, double maxForce, double maxStiffness,
                                 double maxDamping) {
    /** The Novint Falcon's, as CHAI3D rates it, with its roughly 6 cm cube of workspace. */
    public static DeviceCapabilities falcon(String model) {
        return new DeviceCapabilities(model, new Workspace(-0.03, -0.03, -0.03, 0.03, 0.03, 0.03), 8, 3000, 20);
    }
}
