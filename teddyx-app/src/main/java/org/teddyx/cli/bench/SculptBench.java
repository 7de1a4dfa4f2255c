package org.teddyx.cli.bench;

import java.io.PrintStream;
import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.teddyx.cli.Command;
import org.teddyx.cli.OptionValues;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.HdalExtensions;
import org.teddyx.falcon.ServoLoop;
import org.teddyx.falcon.ServoOp;
import org.teddyx.falcon.ServoStats;
import org.teddyx.haptics.Collider;
import org.teddyx.haptics.ForceModel;
import org.teddyx.haptics.HapticSettings;
import org.teddyx.haptics.SlidePath;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.mesh.Distribution;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.sculpt.SculptOptions;
import org.teddyx.sculpt.SculptServoOp;
import org.teddyx.sculpt.SculptSession;
import org.teddyx.sculpt.SculptWorker;
import org.teddyx.sculpt.SphereTool;
import org.teddyx.sculpt.ToolInput;
import org.teddyx.sculpt.ToolMode;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code ./teddyx bench sculpt}: the servo tick (read the device, the Collider's force, hand the
 * tool to sculpting) at 1 kHz on the HDAL's servo thread, as the app runs it with a device (the
 * simulated one's thread: native, attached to the JVM, real-time when the system allows it),
 * sliding around a figure of about 100k triangles, first with no edits, then while the sculpting worker carves along the same path and
 * swaps a refitted haptic model in every few milliseconds, then with no edits on the carved
 * figure: p50 / p99 / p99.9 / max per tick of each, with the ratio of the p99s, and what the edits
 * cost on the worker (steps, swaps, milliseconds per step). The first two run beside a peer, the
 * thesis's set-up of ode4j colliding every triangle near the cursor ({@link Collider#everyContact}),
 * on the same figure and path.
 */
@CommandLine.Command(name = "sculpt", description = "servo-tick time while sculpting edits run on a 100k-triangle figure, beside ticks without edits and the every-contact Collider")
final class SculptBench implements Command {
    private static final double DEPTH = 0.001;
    private static final int LAP_TICKS = 2500;

    @Option(names = "--seconds", paramLabel = "N", converter = OptionValues.Positive.class, description = "seconds of each phase")
    private int seconds = 5;

    @Option(names = "--grid", paramLabel = "N", converter = OptionValues.Positive.class,
            description = "the cube sphere's grid per face (92: about 100k triangles)")
    private int n = 92;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        TriangleMesh figure = Shapes.cubeSphere(n);
        HapticSettings settings = HapticSettings.defaults(ForceModel.THESIS);
        ViewTransform view = ViewTransform.fit(figure.bounds(), settings.device(), new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
        double[] path = SlidePath.lap(figure, view, settings.cursorRadius(), DEPTH, LAP_TICKS);
        double toolRadius = settings.cursorRadius() / view.scale();

        // The Collider the app uses, and its peer: the thesis's set-up, ode4j colliding every
        // triangle near the cursor. Both are handed every model; one ticks at a time.
        Collider collider = new Collider(settings);
        Collider everyContact = Collider.everyContact(settings);
        ToolInput input = new ToolInput();
        long t0 = System.nanoTime();
        SculptSession session = new SculptSession(figure, SculptOptions.defaults(), new SphereTool(ToolMode.CARVE, toolRadius, 1),
                input, m -> {
                    collider.setModel(m);
                    everyContact.setModel(m);
                }, () -> { });
        long t1 = System.nanoTime();
        BenchLoop loop = new BenchLoop();
        SculptServoOp op = new SculptServoOp(loop, collider, input);
        op.setView(view);
        SculptServoOp peer = new SculptServoOp(loop, everyContact, input);
        peer.setView(view);

        out.printf(Locale.ROOT, "sculpt bench: cube sphere of %d triangles fitted to the Falcon's workspace; %d s per phase, "
                + "1 kHz servo thread sliding %.1f mm deep with a %.1f mm cursor (the carving tool); thesis force model%n",
                figure.triangleCount(), seconds, 1000 * DEPTH, 1000 * settings.cursorRadius());
        out.printf(Locale.ROOT, "set-up: sculpture, graphic buffers and haptic model in %.0f ms; %s %s, GC %s, %d cores%n",
                (t1 - t0) / 1e6, System.getProperty("java.vm.name"), System.getProperty("java.version"), collectors(),
                Runtime.getRuntime().availableProcessors());
        AtomicReference<Throwable> failure = new AtomicReference<>();
        long[] idle;
        long[] idleCold;
        long[] idlePeer;
        long[] editing;
        long[] editingCold;
        long[] editingPeer;
        long[] after;
        long[] idleFixed;
        long[] editingFixed;
        SculptSession.Stats stats;
        int triangles;
        try (HapticDevice device = HapticDevice.open("simulated"); SculptWorker worker = new SculptWorker(session, failure::set)) {
            device.start();
            out.printf(Locale.ROOT, "servo thread: the HDAL's, real-time (SCHED_FIFO) %s%n", HdalExtensions.servoRealtime() ? "yes" : "no");
            out.printf(Locale.ROOT, "%-36s %8s %8s %8s %8s %8s %8s %10s %8s%n", "phase", "ticks", "p50 us", "p99 us", "p99.9 us", "max us",
                    "late", "warm-up us", "busy us");
            // Warm-up (compiled code for the tick, the steps and the refit), then undone: the
            // phases start from the figure as built.
            servo(device, loop, peer, path, 1, false, false, null, out);
            servo(device, loop, op, path, 2, false, true, null, out);
            servo(device, loop, op, path, 1, true, true, null, out);
            undoAll(worker);
            // The peer as the thesis ran it: no warm-ups. Ours beside it without them, then as
            // the app runs it, warmed up before each tick.
            idlePeer = servo(device, loop, peer, path, seconds, false, false, "no edits, every contact (peer)", out);
            idleCold = servo(device, loop, op, path, seconds, false, false, "no edits, not warmed up", out);
            idle = servo(device, loop, op, path, seconds, false, true, "no edits", out);
            editingPeer = servo(device, loop, peer, path, seconds, true, false, "carving, every contact (peer)", out);
            undoAll(worker);
            editingCold = servo(device, loop, op, path, seconds, true, false, "carving, not warmed up", out);
            undoAll(worker);
            SculptSession.Stats before = worker.call(SculptSession::stats).get(10, TimeUnit.SECONDS);
            editing = servo(device, loop, op, path, seconds, true, true, "carving (worker stamping)", out);
            SculptSession.Stats done = worker.call(SculptSession::stats).get(10, TimeUnit.SECONDS);
            stats = new SculptSession.Stats(done.steps() - before.steps(), done.hapticSwaps() - before.hapticSwaps(),
                    done.stampNanos() - before.stampNanos(), done.graphicNanos() - before.graphicNanos(),
                    done.hapticNanos() - before.hapticNanos());
            after = servo(device, loop, op, path, seconds, false, true, "no edits, carved figure", out);
            triangles = worker.call(s -> s.sculpture().mesh().faceCount()).get(10, TimeUnit.SECONDS);
            // The machine's own tail: the same work every tick (and warm-up), as long at the
            // median as the ticks without edits and while carving, on the same thread at the same rate.
            idleFixed = servo(device, loop, fixedWork(device, loop, path, Distribution.rank(idle, 0.5), out), path, seconds, false, true,
                    "fixed work, no-edits p50 (machine)", out);
            editingFixed = servo(device, loop, fixedWork(device, loop, path, Distribution.rank(editing, 0.5), out), path, seconds, false, true,
                    "fixed work, carving p50 (machine)", out);
        }
        if (failure.get() != null) {
            err.println("sculpting failed: " + failure.get());
            return 1;
        }
        out.printf(Locale.ROOT, "p99 against the peer (every contact), neither warmed up: %.2f without edits, %.2f while carving%n",
                Distribution.rank(idleCold, 0.99) / (double) Distribution.rank(idlePeer, 0.99), Distribution.rank(editingCold, 0.99) / (double) Distribution.rank(editingPeer, 0.99));
        out.printf(Locale.ROOT, "p99 warmed up / not warmed up: %.2f without edits, %.2f while carving (p50: %.2f, %.2f)%n",
                Distribution.rank(idle, 0.99) / (double) Distribution.rank(idleCold, 0.99), Distribution.rank(editing, 0.99) / (double) Distribution.rank(editingCold, 0.99),
                Distribution.rank(idle, 0.5) / (double) Distribution.rank(idleCold, 0.5), Distribution.rank(editing, 0.5) / (double) Distribution.rank(editingCold, 0.5));
        out.printf(Locale.ROOT, "p99 against fixed work of the same p50 (the machine's tail): %.2f without edits, %.2f while carving%n",
                Distribution.rank(idle, 0.99) / (double) Distribution.rank(idleFixed, 0.99), Distribution.rank(editing, 0.99) / (double) Distribution.rank(editingFixed, 0.99));
        out.printf(Locale.ROOT, "p99 while carving / p99 without edits: %.2f (before carving), %.2f (after, same figure as carved)%n",
                Distribution.rank(editing, 0.99) / (double) Distribution.rank(idle, 0.99), Distribution.rank(editing, 0.99) / (double) Distribution.rank(after, 0.99));
        double steps = Math.max(1, stats.steps());
        out.printf(Locale.ROOT, "carving: %d steps (%.0f/s), %d haptic models swapped in; per step %.2f ms sculpting, "
                + "%.2f ms graphic buffers, %.2f ms haptic refit; %d triangles after%n", stats.steps(), stats.steps() / (double) seconds,
                stats.hapticSwaps(), stats.stampNanos() / steps / 1e6, stats.graphicNanos() / steps / 1e6,
                stats.hapticNanos() / steps / 1e6, triangles);
        if (collider.faultCount() > 0) {
            out.println("collider faults: " + collider.faultCount() + ", last: " + collider.lastFault());
        }
        return Command.OK;
    }

    /**
     * Fixed work whose ticks on the servo thread last {@code nanos} at the median: sized from its
     * time once warm, then once more from a second of ticks at 1 kHz (a paced tick starts colder).
     */
    private static FixedWork fixedWork(HapticDevice device, BenchLoop loop, double[] path, long nanos, PrintStream out)
            throws Exception {
        FixedWork work = FixedWork.lasting(nanos);
        long paced = p(servo(device, loop, work, path, 1, false, true, null, out), 0.5);
        return work.scaled(nanos / (double) Math.max(1, paced));
    }

    /** Undoes every stroke, so a phase starts from the figure as built. */
    private static void undoAll(SculptWorker worker) throws Exception {
        while (worker.undo().get(10, TimeUnit.SECONDS)) {
            // one stroke a call
        }
    }

    /**
     * Runs the servo op on the device's servo thread for {@code seconds} (a tick a millisecond),
     * warmed up before each tick ({@link ServoOp#warmUp()}) when {@code warm}; prints a row for
     * {@code phase} (none when null) and returns each tick's time, ns, sorted. "late" counts the
     * deadlines the servo thread missed (it woke a whole period late); "warm-up us" is the mean
     * warm-up, which runs between ticks, outside the tick's time; "busy us" the servo thread's
     * busy time per tick: ticks, warm-ups, and the waits on the processor after them.
     */
    private static long[] servo(HapticDevice device, BenchLoop loop, ServoOp op, double[] path, int seconds, boolean engaged,
            boolean warm, String phase, PrintStream out) throws Exception {
        int ticks = 1000 * seconds;
        // Each phase starts with the heap collected, so one phase's garbage (the peer makes a great
        // deal) is not collected during the next.
        System.gc();
        Thread.sleep(200);
        Timed timed = warm ? new WarmedUp(op, loop, path, ticks, engaged) : new Timed(op, loop, path, ticks, engaged);
        HdalExtensions.resetServoStats();
        device.createServoOp(timed, false);
        if (!timed.done.await(2L * seconds + 30, TimeUnit.SECONDS)) {
            throw new IllegalStateException("the servo thread ran " + HdalExtensions.servoStats().opCalls() + " of " + ticks
                    + " ticks in " + (2L * seconds + 30) + " s");
        }
        ServoStats stats = HdalExtensions.servoStats();
        loop.set(0, 0, 0, 0);
        op.doIt(); // let go of the tool between phases
        Thread.sleep(50);
        long[] sorted = timed.times.clone();
        Arrays.sort(sorted);
        if (phase == null) {
            return sorted;
        }
        out.printf(Locale.ROOT, "%-36s %8d %8.1f %8.1f %8.1f %8.1f %8d %10s %8.1f%n", phase, ticks, Distribution.rank(sorted, 0.5) / 1e3,
                Distribution.rank(sorted, 0.99) / 1e3, Distribution.rank(sorted, 0.999) / 1e3, sorted[ticks - 1] / 1e3, stats.missedTicks(),
                warm ? String.format(Locale.ROOT, "%.1f", stats.nanosPerWarmUp() / 1e3) : "-", stats.busyNanosPerTick() / 1e3);
        return sorted;
    }

    /** Plays the path to an op on the servo thread, one position a tick, and times each tick. */
    private static class Timed extends ServoOp {
        final ServoOp op;
        final long[] times;
        final CountDownLatch done = new CountDownLatch(1);
        private final BenchLoop loop;
        private final double[] path;
        private final boolean engaged;
        private int i;

        Timed(ServoOp op, BenchLoop loop, double[] path, int ticks, boolean engaged) {
            this.op = op;
            this.loop = loop;
            this.path = path;
            this.engaged = engaged;
            this.times = new long[ticks];
        }

        @Override
        public int doIt() {
            if (i == times.length) {
                done.countDown();
                return HDAL.HDL_SERVOOP_EXIT;
            }
            int k = 3 * (i % (path.length / 3));
            loop.set(path[k], path[k + 1], path[k + 2], engaged ? HDAL.HDL_BUTTON_1 : 0);
            long a = System.nanoTime();
            op.doIt();
            times[i++] = System.nanoTime() - a;
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
    }

    /** {@link Timed}, the op warmed up before each tick as the app's servo thread does. */
    private static final class WarmedUp extends Timed {
        WarmedUp(ServoOp op, BenchLoop loop, double[] path, int ticks, boolean engaged) {
            super(op, loop, path, ticks, engaged);
        }

        @Override
        public void warmUp() {
            op.warmUp();
        }
    }

    private static long p(long[] sorted, double q) {
        return Distribution.rank(sorted, q);
    }

    private static String collectors() {
        List<String> names = new ArrayList<>();
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            names.add(gc.getName());
        }
        return String.join("/", names);
    }

    /**
     * The same work every tick, no allocation: passes over a block of floats about as large as
     * the triangles a tick reads. How its ticks spread at 1 kHz on the servo thread is the
     * machine's doing alone (caches, interrupts, the hypervisor), the reference for the ticks'.
     */
    static final class FixedWork extends ServoOp {
        private static final float[] DATA = new float[32 * 1024];
        /** Floats a unit of work reads: the block is read unit by unit, wrapping round. */
        private static final int UNIT = 1024;
        private final int units;
        private double sink;

        static {
            java.util.Random random = new java.util.Random(1);
            for (int i = 0; i < DATA.length; i++) {
                DATA[i] = random.nextFloat();
            }
        }

        private FixedWork(int units) {
            this.units = units;
        }

        /** Fixed work whose ticks last about {@code nanos} each once warm. */
        static FixedWork lasting(long nanos) {
            FixedWork one = new FixedWork(1);
            long best = Long.MAX_VALUE;
            for (int i = 0; i < 20_000; i++) {
                long a = System.nanoTime();
                one.doIt();
                best = Math.min(best, System.nanoTime() - a);
            }
            return new FixedWork((int) Math.max(1, Math.round(nanos / (double) Math.max(1, best))));
        }

        /** This work, {@code factor} times as much. */
        FixedWork scaled(double factor) {
            return new FixedWork((int) Math.max(1, Math.round(units * factor)));
        }

        @Override
        public int doIt() {
            double s = sink;
            for (int u = 0; u < units; u++) {
                int from = (u * UNIT) % DATA.length;
                for (int i = from; i < from + UNIT; i += 4) {
                    s += Math.sqrt(DATA[i] * DATA[i + 1] + DATA[i + 2]) * DATA[i + 3];
                }
            }
            sink = s;
            return HDAL.HDL_SERVOOP_CONTINUE;
        }

        /** The same passes once more: warmed up as the Collider's ticks are. */
        @Override
        public void warmUp() {
            doIt();
        }
    }

    /** The device as the bench plays it: a position and buttons set before each tick. */
    private static final class BenchLoop implements ServoLoop {
        private final DeviceCapabilities capabilities = DeviceCapabilities.falcon("sculpt bench");
        private volatile double x, y, z;
        private volatile int buttons;

        void set(double px, double py, double pz, int b) {
            x = px;
            y = py;
            z = pz;
            buttons = b;
        }

        @Override
        public int createServoOp(ServoOp op, boolean blocking) {
            throw new UnsupportedOperationException("the bench runs its op itself");
        }

        @Override
        public void destroyServoOp(int handle) { }

        @Override
        public void toolPosition(double[] out) {
            out[0] = x;
            out[1] = y;
            out[2] = z;
        }

        @Override
        public int toolButtons() {
            return buttons;
        }

        @Override
        public void setToolForce(double[] force) { }

        @Override
        public int state() {
            return HDAL.HDAL_ISREADY;
        }

        @Override
        public DeviceCapabilities capabilities() {
            return capabilities;
        }
    }
}
