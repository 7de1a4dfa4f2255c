package org.teddyx.falcon;

/**
 * A servo op, as in the thesis (Section IV): Java has no function pointers, so the callback the
 * servo thread calls about 1000 times a second is the {@link #doIt()} method of a subclass.
 *
 * <p>{@link HDAL#hdlCreateServoOp} stores the op's handle in {@link #handle}; {@link #params}
 * holds whatever the op needs (HDAL's {@code void *pParam}). {@code doIt()} returns
 * {@link HDAL#HDL_SERVOOP_CONTINUE} to be called again on the next tick, or
 * {@link HDAL#HDL_SERVOOP_EXIT} to be removed. It runs on the servo thread: it must return
 * quickly (well under a millisecond) and should not allocate. An exception it throws is
 * reported, the op is removed and the force is zeroed.
 *
 * <p>An extension of HDAL's: an op that overrides {@link #warmUp()} is also called there shortly
 * before each tick, on the same thread. Between ticks the processor idles and, under a hypervisor
 * above all, loses the op's code and data from its caches and its branch history; an op that
 * reads much of them every tick (the Collider searching a fine mesh) then runs half again as long.
 * A warm-up that does the tick's reading once more, at the last tick's position, puts them back,
 * so the tick itself, between reading the device and sending the force, is as fast as when the
 * processor never idled.
 */
public abstract class ServoOp {
    /** The handle {@code hdlCreateServoOp} returned; {@link HDAL#HDL_INVALID_HANDLE} before. */
    public int handle = HDAL.HDL_INVALID_HANDLE;

    /** Data for the op, the thesis's replacement for HDAL's {@code pParam}. */
    public Object params;

    /**
     * Whether this op's class overrides {@link #warmUp()}: the servo loop wakes early for an op
     * that does, and for no other. Read by the native loop when the op is created.
     */
    private final boolean warmsUp = overridesWarmUp(getClass());

    /** Called on the servo thread; returns {@code HDL_SERVOOP_CONTINUE} or {@code HDL_SERVOOP_EXIT}. */
    public abstract int doIt();

    /**
     * Called on the servo thread some 150 us (and the last warm-up's length) before each tick of a
     * non-blocking op, unless the tick is already that late: rehearse the tick's reads here, and
     * change nothing the tick computes from. Must return quickly; an exception it throws is
     * handled as one from {@link #doIt()}. Does nothing unless overridden.
     */
    public void warmUp() {
        // nothing to warm
    }

    /** Whether the servo loop should warm this op up before its ticks. */
    public final boolean warmsUp() {
        return warmsUp;
    }

    private static boolean overridesWarmUp(Class<?> type) {
        try {
            return type.getMethod("warmUp").getDeclaringClass() != ServoOp.class;
        } catch (NoSuchMethodException e) {
            throw new AssertionError("ServoOp.warmUp is public", e);
        }
    }
}
