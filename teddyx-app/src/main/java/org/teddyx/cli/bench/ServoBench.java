package org.teddyx.cli.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.atomic.AtomicBoolean;
import org.teddyx.cli.Command;
import org.teddyx.cli.OptionValues;
import org.teddyx.cli.UsageException;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.HdalExtensions;
import org.teddyx.falcon.ServoOp;
import org.teddyx.falcon.ServoStats;
import org.teddyx.io.Quoted;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code ./teddyx bench servo [--seconds N | --ticks N]}: the cost of the JNI upcall to
 * {@code doIt()} beside a plain Java-to-native call, and the native 1 kHz servo loop's tick-period
 * jitter and missed ticks over N seconds (default 60), or until the loop has run N ticks, first
 * idle, then under a garbage-heavy Java load. A phase of N ticks lasts however long the machine
 * takes to run them (a short one is a smoke run of the bench, not a measurement).
 */
@CommandLine.Command(name = "servo", description = "JNI upcall cost and servo-loop jitter, idle and under GC load (--seconds N or --ticks N)")
final class ServoBench implements Command {
    private static final int DEFAULT_SECONDS = 60;
    private static final int UPCALL_BATCH = 1_000_000;

    @Option(names = "--seconds", paramLabel = "N", converter = WholeSeconds.class, description = "seconds of each phase (default 60)")
    private Integer seconds;

    @Option(names = "--ticks", paramLabel = "N", converter = WholeTicks.class, description = "or ticks of the loop in each phase")
    private Integer ticks;

    /** A whole number of {@code unit}, from 1. */
    private abstract static class Count implements CommandLine.ITypeConverter<Integer> {
        private final String unit;

        Count(String unit) {
            this.unit = unit;
        }

        @Override
        public Integer convert(String value) {
            int n;
            try {
                n = Integer.parseInt(value);
            } catch (NumberFormatException e) {
                throw new OptionValues.Refused(option -> option + " " + Quoted.of(value) + ": expected a whole number of " + unit);
            }
            if (n < 1) {
                throw new OptionValues.Refused(option -> option + " " + Quoted.of(value) + ": must be at least 1");
            }
            return n;
        }
    }

    static final class WholeSeconds extends Count {
        WholeSeconds() {
            super("seconds");
        }
    }

    static final class WholeTicks extends Count {
        WholeTicks() {
            super("ticks");
        }
    }

    /** The servo op the loop runs: an empty doIt(), so what is measured is the loop and the upcall. */
    private static final class Empty extends ServoOp {
        @Override
        public int doIt() {
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        if (seconds != null && ticks != null) {
            throw new UsageException("--seconds or --ticks, not both");
        }
        Length length = ticks != null ? new Length(0, ticks) : new Length(seconds != null ? seconds : DEFAULT_SECONDS, 0);
        List<String> collectors = new ArrayList<>();
        for (var gc : java.lang.management.ManagementFactory.getGarbageCollectorMXBeans()) {
            collectors.add(gc.getName());
        }
        out.printf("servo bench: %s per phase, %d cores, collectors %s%n", length,
                Runtime.getRuntime().availableProcessors(), String.join(", ", collectors));

        double upcall = bestNanosPerCall(() -> HdalExtensions.callDoIt(new Empty(), UPCALL_BATCH));
        double plain = bestNanosPerCall(() -> {
            for (int i = 0; i < UPCALL_BATCH; i++) {
                HdalExtensions.emptyCall();
            }
            return UPCALL_BATCH;
        });
        out.printf("upcall doIt() from native: %.1f ns/call; plain Java->native call (peer): %.1f ns/call; ratio %.2f%n",
                upcall, plain, upcall / plain);

        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            device.createServoOp(new Empty(), false);
            out.printf("servo thread real-time (SCHED_FIFO): %s%n", HdalExtensions.servoRealtime() ? "yes" : "no");
            out.printf("%-8s %8s %7s %9s %9s %9s %12s%n", "phase", "ticks", "missed", "p50 us", "p99 us", "max us",
                    "ns/doIt()");
            ServoStats idle = phase(length, false);
            print(out, "idle", idle);
            ServoStats loaded = phase(length, true);
            print(out, "garbage", loaded);
            out.printf("p99 jitter loaded/idle: %.2f; upcall on the servo thread loaded/idle: %.2f%n",
                    ratio(loaded.p99JitterNanos(), idle.p99JitterNanos()),
                    ratio(loaded.nanosPerOpCall(), idle.nanosPerOpCall()));
        }
        return Command.OK;
    }

    /** How long a phase lasts: whole seconds, or a count of the loop's ticks (seconds 0 then). */
    private record Length(int seconds, long ticks) {
        @Override
        public String toString() {
            return seconds > 0 ? seconds + " s" : ticks + " ticks";
        }
    }

    /** Runs the loop for a phase, with or without the garbage load, and returns its statistics. */
    private static ServoStats phase(Length length, boolean garbage) throws InterruptedException {
        AtomicBoolean stop = new AtomicBoolean();
        List<Thread> load = new ArrayList<>();
        if (garbage) {
            for (int i = 0; i < Runtime.getRuntime().availableProcessors(); i++) {
                Thread t = new Thread(() -> makeGarbage(stop), "garbage-" + i);
                t.setDaemon(true);
                load.add(t);
                t.start();
            }
        }
        // Warm up (and let the load reach its steady state), then measure.
        if (length.seconds() > 0) {
            Thread.sleep(500);
            HdalExtensions.resetServoStats();
            Thread.sleep(length.seconds() * 1000L);
        } else {
            HdalExtensions.resetServoStats();
            awaitTicks(length.ticks());
            HdalExtensions.resetServoStats();
            awaitTicks(length.ticks());
        }
        ServoStats stats = HdalExtensions.servoStats();
        stop.set(true);
        for (Thread t : load) {
            t.join();
        }
        return stats;
    }

    /** Waits until the loop has counted {@code ticks} since its statistics were reset. */
    private static void awaitTicks(long ticks) throws InterruptedException {
        while (HdalExtensions.servoStats().ticks() < ticks) {
            Thread.sleep(1);
        }
    }

    /**
     * Allocation that keeps the collector busy: short-lived arrays of random sizes, a fraction of
     * which survive for a while in a ring, so young collections copy and old ones happen too.
     */
    private static void makeGarbage(AtomicBoolean stop) {
        Object[] ring = new Object[20_000];
        ThreadLocalRandom random = ThreadLocalRandom.current();
        long sink = 0;
        int i = 0;
        while (!stop.get()) {
            byte[] b = new byte[16 + random.nextInt(4096)];
            b[0] = (byte) i;
            sink += b.length;
            if ((i & 7) == 0) {
                ring[random.nextInt(ring.length)] = b;
            }
            i++;
        }
        if (sink == 42) {
            System.out.print(""); // keeps the allocation observable
        }
    }

    interface Calls {
        int run();
    }

    /** The best of five timed batches, in nanoseconds per call (the first batch also warms up). */
    private static double bestNanosPerCall(Calls batch) {
        double best = Double.MAX_VALUE;
        for (int round = 0; round < 6; round++) {
            long t0 = System.nanoTime();
            batch.run();
            long t1 = System.nanoTime();
            if (round > 0) {
                best = Math.min(best, (t1 - t0) / (double) UPCALL_BATCH);
            }
        }
        return best;
    }

    private static void print(PrintStream out, String phase, ServoStats s) {
        out.printf("%-8s %8d %7d %9.1f %9.1f %9.1f %12.1f%n", phase, s.ticks(), s.missedTicks(),
                s.p50JitterNanos() / 1e3, s.p99JitterNanos() / 1e3, s.maxJitterNanos() / 1e3, s.nanosPerOpCall());
    }

    private static double ratio(double a, double b) {
        return b == 0 ? Double.NaN : a / b;
    }
}
