package org.teddyx.falcon;

/**
 * TeddyX's additions to the HDAL, kept out of {@link HDAL} so that class stays a mirror of
 * {@code hdl.h}: error details, the servo loop's statistics, the simulated device's buttons, and
 * the counters and probes that tests and benchmarks need.
 */
public final class HdalExtensions {
    static {
        NativeLibrary.load();
    }

    private HdalExtensions() {}

    /** The one-line description of the most recent HDAL error, without popping it ({@code ""} when none). */
    public static native String lastErrorDetail();

    /** The last exception a servo op threw, handed over once ({@code null} when none since). */
    public static native Throwable takeServoOpException();

    /** Servo ops in the native map. */
    public static native int liveServoOps();

    /** Global references to {@link ServoOp}s the native side holds: equals {@link #liveServoOps()} unless one leaked. */
    public static native long liveServoOpRefs();

    /** How long {@code hdlCreateServoOp(op, true)} waits for the servo thread (default 2000 ms). */
    public static native void setBlockingTimeoutMillis(int millis);

    /** Presses buttons ({@code HDL_BUTTON_*} bits) on the current device, if it is a simulated one. */
    public static native void simulateButtons(int buttons);

    /** The force last sent to the current device, after clamping: {@code force[3]}. */
    public static native void lastWrittenForce(double[] force);

    /** The current device's maximum force (N), stiffness (N/m) and damping (N s/m): {@code limits[3]}. */
    public static native void deviceLimits(double[] limits);

    /** Whether the servo thread got real-time (SCHED_FIFO) scheduling. */
    public static native boolean servoRealtime();

    /** The servo loop's statistics since the last {@link #resetServoStats()}. */
    public static ServoStats servoStats() {
        long[] s = new long[13];
        servoStats(s);
        return new ServoStats(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10], s[11], s[12]);
    }

    private static native void servoStats(long[] out);

    public static native void resetServoStats();

    /**
     * Calls {@code op.doIt()} {@code times} times from native code on this thread, exactly as the
     * servo thread does; returns how many calls returned CONTINUE. For measuring the upcall.
     */
    public static native int callDoIt(ServoOp op, int times);

    /** A native method that does nothing: the cost of a plain Java-to-native call. */
    public static native void emptyCall();
}
