package org.teddyx.falcon;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * A servo loop in pure Java with the native loop's contract ({@link ServoLoop}), stepped one tick
 * at a time by {@link #tick()}: deterministic, instant unit tests of everything above the binding
 * (the Collider, the app), with no native library and no clock.
 *
 * <p>The test plays the hand: {@link #moveTool} and {@link #pressButtons} set what the next ticks
 * read, and {@link #lastForce} says what the last tick sent. Ops run in the order they were
 * created. A blocking op waits for the next {@code tick()} from another thread, up to
 * {@link #setBlockingTimeoutMillis the timeout}; created from inside a tick it fails at once, as
 * on the servo thread.
 */
public final class StubServoLoop implements ServoLoop {
    private static final int DEFAULT_BLOCKING_TIMEOUT_MS = 2000;

    private final DeviceCapabilities capabilities;
    private final Map<Integer, Entry> ops = new LinkedHashMap<>();
    private int nextHandle = 1;
    private long ticks;
    private long blockingTimeoutMillis = DEFAULT_BLOCKING_TIMEOUT_MS;
    private Thread tickingThread;
    private Throwable lastException;

    /** Read at the start of a tick by the ops: written by the test between ticks. */
    private final double[] toolPosition = new double[3];
    private int toolButtons;
    private volatile int state = HDAL.HDAL_ISREADY;
    private final double[] force = new double[3];
    private final double[] lastForce = new double[3];

    private static final class Entry {
        final ServoOp op;
        final boolean blocking;
        boolean done;
        boolean failed;

        Entry(ServoOp op, boolean blocking) {
            this.op = op;
            this.blocking = blocking;
        }
    }

    /** A loop with the Falcon's capabilities. */
    public StubServoLoop() {
        this(DeviceCapabilities.falcon("TeddyX stub servo loop"));
    }

    public StubServoLoop(DeviceCapabilities capabilities) {
        this.capabilities = capabilities;
    }

    /**
     * One servo tick: snapshot the tool, warm up the ops that warm up ({@link ServoOp#warmUp()}),
     * run every op once, send the force. Ops that return {@code HDL_SERVOOP_EXIT} or throw (in the
     * tick or the warm-up) are removed; a throw also zeroes this tick's force.
     */
    public void tick() {
        List<Map.Entry<Integer, Entry>> snapshot;
        synchronized (this) {
            if (tickingThread != null) {
                throw new IllegalStateException("tick() called from inside a tick");
            }
            tickingThread = Thread.currentThread();
            snapshot = new ArrayList<>(ops.entrySet());
        }
        try {
            // As on the native loop: the warm-ups first, as if shortly before the tick.
            for (Map.Entry<Integer, Entry> e : snapshot) {
                if (!e.getValue().blocking && e.getValue().op.warmsUp()) {
                    runOne(e.getKey(), e.getValue(), true);
                }
            }
            for (Map.Entry<Integer, Entry> e : snapshot) {
                runOne(e.getKey(), e.getValue(), false);
            }
        } finally {
            synchronized (this) {
                tickingThread = null;
                double magnitude = Math.sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2]);
                double scale = !Double.isFinite(magnitude) ? 0
                        : magnitude > capabilities.maxForce() ? capabilities.maxForce() / magnitude : 1;
                for (int i = 0; i < 3; i++) {
                    lastForce[i] = force[i] * scale;
                }
                ticks++;
                notifyAll();
            }
        }
    }

    /** Runs an op's tick, or its warm-up ({@code warmUp}), unless an op before it destroyed it. */
    private void runOne(int handle, Entry entry, boolean warmUp) {
        synchronized (this) {
            if (ops.get(handle) != entry) {
                return; /* destroyed by an op that ran earlier this tick, or failed warming up */
            }
        }
        int status;
        boolean failed = false;
        try {
            if (warmUp) {
                entry.op.warmUp();
                status = HDAL.HDL_SERVOOP_CONTINUE;
            } else {
                status = entry.op.doIt();
            }
        } catch (Throwable t) { // like the native loop: whatever doIt throws is reported, never propagated
            synchronized (this) {
                lastException = t;
                java.util.Arrays.fill(force, 0);
            }
            status = HDAL.HDL_SERVOOP_EXIT;
            failed = true;
        }
        synchronized (this) {
            if (entry.blocking) {
                entry.done = true;
                entry.failed = failed;
                ops.remove(handle);
            } else if (status == HDAL.HDL_SERVOOP_EXIT) {
                ops.remove(handle, entry);
            }
        }
    }

    /** Runs {@code n} ticks. */
    public void ticks(int n) {
        for (int i = 0; i < n; i++) {
            tick();
        }
    }

    @Override
    public int createServoOp(ServoOp op, boolean blocking) throws HdalException {
        if (op == null) {
            throw new NullPointerException("createServoOp: the servo op is null");
        }
        Entry entry = new Entry(op, blocking);
        synchronized (this) {
            if (blocking && tickingThread == Thread.currentThread()) {
                throw new HdalException(HDAL.HDL_ERROR_INTERNAL,
                        "a blocking servo op created on the servo thread would wait for itself");
            }
            int handle = nextHandle++;
            op.handle = handle;
            ops.put(handle, entry);
            if (!blocking) {
                return handle;
            }
            long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(blockingTimeoutMillis);
            try {
                while (!entry.done) {
                    long left = deadline - System.nanoTime();
                    if (left <= 0) {
                        ops.remove(handle);
                        throw new HdalException(HDAL.HDL_ERROR_INTERNAL, "blocking servo op " + handle
                                + " did not run within " + blockingTimeoutMillis + " ms: no tick() came");
                    }
                    TimeUnit.NANOSECONDS.timedWait(this, left);
                }
            } catch (InterruptedException e) {
                ops.remove(handle);
                Thread.currentThread().interrupt();
                throw new HdalException(HDAL.HDL_ERROR_INTERNAL, "interrupted waiting for blocking servo op " + handle);
            }
            if (entry.failed) {
                HdalException e = new HdalException(HDAL.HDL_ERROR_INTERNAL, "servo op " + handle + " threw "
                        + lastException);
                e.initCause(lastException);
                throw e;
            }
            return handle;
        }
    }

    @Override
    public synchronized void destroyServoOp(int handle) {
        Entry entry = ops.get(handle);
        if (entry != null && !entry.blocking) {
            ops.remove(handle);
        }
    }

    @Override
    public synchronized void toolPosition(double[] out) {
        System.arraycopy(toolPosition, 0, out, 0, 3);
    }

    @Override
    public synchronized int toolButtons() {
        return toolButtons;
    }

    @Override
    public synchronized void setToolForce(double[] f) {
        System.arraycopy(f, 0, force, 0, 3);
    }

    @Override
    public DeviceCapabilities capabilities() {
        return capabilities;
    }

    /** {@link HDAL#HDAL_ISREADY} unless the test said otherwise with {@link #setState}. */
    @Override
    public int state() {
        return state;
    }

    /** What {@link #state()} reports from now on, e.g. {@link HDAL#HDAL_NOT_CALIBRATED} for an un-homed device. */
    public void setState(int hdalState) {
        state = hdalState;
    }

    /** Puts the tool where the next ticks will read it. */
    public synchronized void moveTool(double x, double y, double z) {
        toolPosition[0] = x;
        toolPosition[1] = y;
        toolPosition[2] = z;
    }

    /** Holds buttons down ({@code HDL_BUTTON_*} bits) for the next ticks. */
    public synchronized void pressButtons(int buttons) {
        toolButtons = buttons;
    }

    /** The force the last tick sent, after clamping, into {@code out[0..2]}. */
    public synchronized void lastForce(double[] out) {
        System.arraycopy(lastForce, 0, out, 0, 3);
    }

    /** Ticks run so far. */
    public synchronized long tickCount() {
        return ticks;
    }

    /** Servo ops still registered. */
    public synchronized int liveServoOps() {
        return ops.size();
    }

    /** The last exception an op threw, handed over once. */
    public synchronized Throwable takeServoOpException() {
        Throwable t = lastException;
        lastException = null;
        return t;
    }

    public synchronized void setBlockingTimeoutMillis(long millis) {
        blockingTimeoutMillis = Math.max(1, millis);
    }
}
