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
 */
public abstract class ServoOp {
    /** The handle {@code hdlCreateServoOp} returned; {@link HDAL#HDL_INVALID_HANDLE} before. */
    public int handle = HDAL.HDL_INVALID_HANDLE;

    /** Data for the op, the thesis's replacement for HDAL's {@code pParam}. */
    public Object params;

    /** Called on the servo thread; returns {@code HDL_SERVOOP_CONTINUE} or {@code HDL_SERVOOP_EXIT}. */
    public abstract int doIt();
}
