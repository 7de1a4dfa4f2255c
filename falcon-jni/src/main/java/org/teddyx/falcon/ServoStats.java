package org.teddyx.falcon;

/**
 * The servo loop's figures over a span of time: ticks run, deadlines missed (skipped because a
 * tick woke a whole period late), servo op upcalls and the time spent in them, and the tick-period
 * jitter |period - 1 ms| at the median, the 99th percentile (1 us resolution) and its maximum;
 * and the warm-ups run before the ticks ({@link ServoOp#warmUp()}), the time spent in them, and the
 * time spent waiting on the processor between them and their ticks (warm-up calls count each op
 * warmed up); and the ticks with ops to warm up, each counted once, with the tick: warmed up, or
 * without because the thread woke too late for its warm-up, or because warm-ups were resting after
 * a few too long to end before their ticks.
 */
public record ServoStats(long ticks, long missedTicks, long opCalls, long opNanos,
                         long p50JitterNanos, long p99JitterNanos, long maxJitterNanos,
                         long warmUpCalls, long warmUpNanos, long warmUpWaitNanos,
                         long warmedUpTicks, long lateForWarmUp, long restedFromWarmUp) {
    /** Mean nanoseconds per servo op call, or 0 when none ran. */
    public double nanosPerOpCall() {
        return opCalls == 0 ? 0 : (double) opNanos / opCalls;
    }

    /** Mean nanoseconds per tick the loop's thread was busy: ops, warm-ups and the waits after them. */
    public double busyNanosPerTick() {
        return ticks == 0 ? 0 : (double) (opNanos + warmUpNanos + warmUpWaitNanos) / ticks;
    }

    /** Mean nanoseconds per warm-up call, or 0 when none ran. */
    public double nanosPerWarmUp() {
        return warmUpCalls == 0 ? 0 : (double) warmUpNanos / warmUpCalls;
    }
}
