package org.teddyx.falcon;

/**
 * The servo loop's figures over a span of time: ticks run, deadlines missed (skipped because a
 * tick woke a whole period late), servo op upcalls and the time spent in them, and the tick-period
 * jitter |period - 1 ms| at the median, the 99th percentile (1 us resolution) and its maximum;
 * and the warm-ups run before the ticks ({@link ServoOp#warmUp()}) and the time spent in them.
 */
public record ServoStats(long ticks, long missedTicks, long opCalls, long opNanos,
                         long p50JitterNanos, long p99JitterNanos, long maxJitterNanos,
                         long warmUpCalls, long warmUpNanos) {
    /** Mean nanoseconds per servo op call, or 0 when none ran. */
    public double nanosPerOpCall() {
        return opCalls == 0 ? 0 : (double) opNanos / opCalls;
    }

    /** Mean nanoseconds per warm-up call, or 0 when none ran. */
    public double nanosPerWarmUp() {
        return warmUpCalls == 0 ? 0 : (double) warmUpNanos / warmUpCalls;
    }
}
