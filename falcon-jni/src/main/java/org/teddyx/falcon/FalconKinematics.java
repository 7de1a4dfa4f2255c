package org.teddyx.falcon;

/**
 * The Novint Falcon's kinematics, from the native driver, callable without a device: encoders to
 * a position (forward kinematics by Newton's method on the inverse kinematics) and a force to the
 * three int16 motor commands the driver would send (J^T F, limited to the Falcon's 8 N, the torque
 * limit of 30 and the int16 range). Positions are metres in the device frame, the workspace centred
 * near z = 0.125 m. {@code ./teddyx falcon kinematics} reads encoders on standard input through these.
 */
public final class FalconKinematics {
    static {
        NativeLibrary.load();
    }

    private FalconKinematics() {}

    /** The end effector's position for three encoder counts into {@code position[3]}; false if no position has them. */
    public static native boolean forward(int e1, int e2, int e3, double[] position);

    /** The three motor angles (radians) of a position into {@code theta[3]}; false if an arm cannot reach it. */
    public static native boolean inverse(double[] position, double[] theta);

    /**
     * The motor commands for a force (N) with the arms at the given encoders, into
     * {@code commands[3]}; false if the encoders match no position.
     */
    public static native boolean motorCommands(int e1, int e2, int e3, double[] force, int[] commands);
}
