package org.teddyx.feel;

import java.util.function.LongSupplier;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.ServoLoop;
import org.teddyx.falcon.ServoOp;
import org.teddyx.haptics.Collider;
import org.teddyx.haptics.PaintFeel;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.mesh.Vec3;

/**
 * The servo op that lets the user feel the figure, CHAI3D's three steps on every tick: read the
 * device (its position and HDAL state), compute the force (the {@link Collider}, through the
 * workspace-to-scene mapping of that tick), send the force the Collider passes; then publish the
 * tick for the graphics thread. The Collider is told whether the device is ready (homed) and
 * alone decides when force is sent; this op arms nothing of its own. It allocates nothing, never
 * blocks and takes no lock: the mesh and the viewer's rotation reach it as immutable values the Collider
 * swaps in at the start of a tick, and its own results leave through a {@link SnapshotExchange}.
 */
final class FeelServoOp extends ServoOp {
    /** The rate is measured over windows of this length. */
    static final long RATE_WINDOW_NANOS = 200_000_000L;

    private final ServoLoop loop;
    private final Collider collider;
    private final LongSupplier clock;
    private final SnapshotExchange exchange;
    private final SessionRecording recording;
    private final double maxForce;
    private final double stiffness;
    private volatile boolean stopping;
    /** Painting: the contact is felt as {@link PaintFeel}'s light touch with drag, not the clay's push. */
    private volatile boolean paintTouch;
    private final double[] lastPosition = new double[3];
    private final double[] velocity = new double[3];
    private final double[] normal = new double[3];
    private long lastNow = Long.MIN_VALUE;
    private volatile boolean exited;

    private final double[] position = new double[3];
    private final double[] force = new double[3];
    private final double[] computed = new double[3];
    private final double[] sent = new double[3];
    private final double[] cursor = new double[3];
    private final double[] proxy = new double[3];
    private final double[] contact = new double[3];
    private final double[] meshForce = new double[3];
    private long start = Long.MIN_VALUE;
    private long ticks, readyTicks, contactTicks;
    private double contactSum, peak;
    private long windowStart, windowTicks;
    private double rateHz;

    FeelServoOp(ServoLoop loop, Collider collider, LongSupplier clock, SnapshotExchange exchange, SessionRecording recording) {
        this.loop = loop;
        this.collider = collider;
        this.clock = clock;
        this.exchange = exchange;
        this.recording = recording;
        this.maxForce = loop.capabilities().maxForce();
        this.stiffness = collider.settings().stiffness();
    }

    @Override
    public int doIt() {
        if (stopping) {
            sent[0] = sent[1] = sent[2] = 0;
            loop.setToolForce(sent); // every shutdown sends zero force
            exited = true;
            return HDAL.HDL_SERVOOP_EXIT;
        }
        // 1. Read the device.
        loop.toolPosition(position);
        int state = loop.state();
        long now = clock.getAsLong();
        if (start == Long.MIN_VALUE) {
            start = now;
            windowStart = now;
        }
        // 2. Compute the interaction force, and 3. send it: the Collider passes it to a ready
        // device only (an un-homed Falcon does not know where its arms are), and only once it
        // has been small for a few ticks, so a device homed inside the figure is not thrown out.
        boolean ready = state == HDAL.HDAL_ISREADY;
        boolean sending = collider.tick(position, now, ready, force);
        collider.computedForce(computed);
        trackVelocity(now);
        if (paintTouch) {
            // The brush's light touch with drag, made from the force the gate passed: none stays none.
            paintFeel();
        }
        loop.setToolForce(force);

        ticks++;
        double magnitude = Vec3.length(force[0], force[1], force[2]);
        if (ready) {
            readyTicks++;
            if (magnitude > 0) {
                contactTicks++;
                contactSum += magnitude;
                peak = Math.max(peak, magnitude);
            }
        }
        windowTicks++;
        if (now - windowStart >= RATE_WINDOW_NANOS) {
            rateHz = windowTicks * 1e9 / (now - windowStart);
            windowStart = now;
            windowTicks = 0;
        }
        ViewTransform view = collider.view();
        view.toMesh(position[0], position[1], position[2], cursor);
        contactPoint(position, computed, view);
        view.directionToMesh(computed[0], computed[1], computed[2], meshForce);
        double seconds = (now - start) * 1e-9;
        exchange.publish(ticks, seconds, position, cursor, collider.settings().cursorRadius() / view.scale(), computed,
                meshForce, maxForce, sending, state, rateHz, readyTicks, contactTicks, contactSum, peak, proxy);
        if (recording != null) {
            recording.add(seconds, position, force);
        }
        return HDAL.HDL_SERVOOP_CONTINUE;
    }

    /** Paint mode on or off, from the next tick; any thread. */
    void setPaintTouch(boolean on) {
        paintTouch = on;
    }

    /**
     * The device's velocity by finite differences of successive ticks, low-passed (time constant
     * 10 ms) since differentiating encoder positions amplifies their noise.
     */
    private void trackVelocity(long now) {
        if (lastNow != Long.MIN_VALUE && now > lastNow) {
            double dt = (now - lastNow) * 1e-9, a = dt / (dt + 0.01);
            for (int i = 0; i < 3; i++) {
                velocity[i] += a * ((position[i] - lastPosition[i]) / dt - velocity[i]);
            }
        }
        System.arraycopy(position, 0, lastPosition, 0, 3);
        lastNow = now;
    }

    /**
     * The Collider's push, which is the clay's stiffness times the depth, becomes the brush's light
     * touch: along the same normal, a fraction of it, with friction against the sliding.
     */
    private void paintFeel() {
        double m = Vec3.length(force[0], force[1], force[2]);
        if (m == 0) {
            return;
        }
        for (int i = 0; i < 3; i++) {
            normal[i] = force[i] / m;
        }
        PaintFeel.force(normal, m / stiffness, velocity, stiffness, force);
    }

    /**
     * Where the tool touches the figure, in the figure's frame, into {@link #proxy}: the god
     * object's proxy when the force model keeps one; otherwise the device point moved out of the
     * surface by the spring's extension, force / stiffness, which is where the penalty models'
     * spring rests (exact while the force is below the device's maximum and the hand is still:
     * the damper adds its velocity term, a few hundredths of a millimetre at hand speeds).
     */
    private void contactPoint(double[] device, double[] f, ViewTransform view) {
        if (collider.proxyPosition(contact)) {
            view.toMesh(contact[0], contact[1], contact[2], proxy);
            return;
        }
        for (int i = 0; i < 3; i++) {
            contact[i] = device[i] + f[i] / stiffness;
        }
        view.toMesh(contact[0], contact[1], contact[2], proxy);
    }

    /** The Collider's warm-up: its search once more, shortly before the tick (nothing once stopping). */
    @Override
    public void warmUp() {
        if (!stopping) {
            collider.warmUp();
        }
    }

    /** Asks the op to send zero force on its next tick and leave. Any thread. */
    void stop() {
        stopping = true;
    }

    /** Whether the op has sent its last (zero) force and left. */
    boolean exited() {
        return exited;
    }
}
