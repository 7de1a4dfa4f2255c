package org.teddyx.falcon;

/**
 * What code above the binding (the Collider, the app) sees of a 1 kHz servo loop: servo ops in,
 * the tool's state and the force on each tick. Two loops keep this contract:
 * {@link HapticDevice}, the native servo thread of the HDAL, and {@link StubServoLoop}, a pure
 * Java loop that a test steps one tick at a time.
 *
 * <p>The contract, as HDAL's (thesis Section IV): every tick reads the device, runs each servo op
 * once, then sends the force the ops set. A non-blocking op runs on every tick until its
 * {@code doIt()} returns {@link HDAL#HDL_SERVOOP_EXIT} or it is destroyed; a blocking op runs on
 * one tick while its creator waits. An op that throws is removed and that tick's force is zero.
 * {@link #toolPosition}, {@link #toolButtons} and {@link #setToolForce} are meant for servo ops,
 * on the loop's own thread.
 */
public interface ServoLoop {
    /**
     * Adds a servo op and returns its handle (also in {@code op.handle}). A blocking op has
     * already run once when this returns.
     *
     * @throws HdalException if the op cannot be added, or a blocking op did not run (no running
     *     loop, timeout, created from the loop's own thread) or threw
     */
    int createServoOp(ServoOp op, boolean blocking) throws HdalException;

    /** Removes a servo op; it is not started again. Unknown or finished handles are ignored. */
    void destroyServoOp(int handle);

    /** The tool position in metres, as read at the start of this tick, into {@code out[0..2]}. */
    void toolPosition(double[] out);

    /** The buttons down at the start of this tick ({@code HDL_BUTTON_*} bits). */
    int toolButtons();

    /** The force in newtons to send at the end of this tick (clamped to the device's maximum). */
    void setToolForce(double[] force);

    /**
     * {@link HDAL#HDAL_ISREADY}, or the {@code HDAL_*} state bits that say why the device is not
     * ready (not homed: {@link HDAL#HDAL_NOT_CALIBRATED}; servo loop stopped; closed). Any thread,
     * the loop's own included: it takes no lock an application thread may hold.
     */
    int state();

    /** What the device can do. */
    DeviceCapabilities capabilities();
}
