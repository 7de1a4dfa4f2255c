package org.teddyx.haptics;

import java.util.concurrent.atomic.AtomicReference;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.haptics.collision.ModelRefitter;
import org.teddyx.mesh.Vec3;

/**
 * The thesis's Collider (Section IV, "Open Dynamics Engine"): each servo tick it places the tool
 * sphere at the device's position, collides it with the mesh through ode4j and turns the contacts
 * into the force to send, by the chosen {@link ForceModel}, through a spring-damper clamped to the
 * device's maximum force.
 *
 * <p>A servo op calls {@link #tick} from the servo thread; nothing else may. The user interface
 * hands over a new mesh ({@link #setModel}, prepared off the servo thread) and a new rotation
 * ({@link #setView}) from any thread; the tick picks both up at its start, so a tick sees one
 * mesh from beginning to end and never waits for the user interface. The tick allocates nothing
 * itself (ode4j's GIMPACT allocates small temporaries inside {@code collide}).
 *
 * <p>Safety, of which the Collider is the one owner ({@link ForceGate}; the native side only clamps
 * the force to the device's maximum, as the last line of defence): the force is zero while the
 * device is not ready, until the computed force has been small for a few ticks, and
 * zero (with the gate closed again) on any fault: a non-finite position or force, time running
 * backward, or an exception anywhere in the tick. A new mesh that changes the force by more than a
 * small force at once (a figure loaded around the cursor) closes the gate too. A sculpting edit's
 * model (the same figure, refitted by a {@link ModelRefitter}) does not: for a few ticks after it
 * is swapped in, the force changes by at most half a small force per tick, so remeshing under the
 * cursor is felt as the clay giving way, not as a click.
 */
public final class Collider {
    /** Forces below this fraction of the maximum count as small for the gate. */
    static final double SMALL_FORCE_FRACTION = 0.05;
    /** Consecutive small ticks (ms at 1 kHz) before forces are sent. */
    static final int TICKS_TO_ARM = 10;
    /** Velocity filter cutoff: well above hand motion, well below the servo rate. */
    static final double VELOCITY_CUTOFF_HZ = 100;
    /**
     * Ticks after an edit's model is swapped in during which the force may change by at most
     * half the small force per tick. Remeshing under the cursor (a collapse, a flip, a new group
     * of face normals) can move the force by more than the small force at once; spread over a few
     * milliseconds that is a soft give of the clay rather than a click, and the gate stays open.
     */
    static final int EDIT_SLEW_TICKS = 8;

    private final HapticSettings settings;
    private final double stiffness;
    private final double damping;
    private final double maxForce;
    private final AtomicReference<CollisionModel> nextModel = new AtomicReference<>();
    private volatile ViewTransform nextView = ViewTransform.identity();

    private CollisionModel model;
    private ViewTransform view = ViewTransform.identity();
    private final Contacts contacts = new Contacts(256);
    private final FaceNormalFilter filter = new FaceNormalFilter(256, FaceNormalFilter.DEFAULT_PARALLEL_DEGREES);
    /** The thesis model's triangles picked before ode4j runs; null: ode4j collides every nearby triangle. */
    private final ForceShapingFaces shaping;
    /** The proxy model's; it reads ode4j's every contact in the peer, its own bounded search otherwise. */
    private final VirtualProxy proxy;
    private final ForceGate gate;
    private final VelocityEstimator velocity = new VelocityEstimator(VELOCITY_CUTOFF_HZ);
    private final double[] goal = new double[3];
    /** Whether {@link #goal} holds the last tick's tool centre, and the tool radius it had (mesh frame). */
    private boolean goalKnown;
    private double goalRadius;
    /** Where a warm-up's contacts go: never those the force is made of. */
    private final Contacts warmUpContacts = new Contacts(256);
    private final double[] spring = new double[3];
    private final double[] extension = new double[3];
    private double lastFx, lastFy, lastFz;
    /** The last tick's force before the gate: what the figure pushes with, sent or not. */
    private final double[] computed = new double[3];
    private final double gateThreshold;
    private boolean swappedThisTick;
    private boolean editedThisTick;
    private int slewTicks;
    private int lastContacts;
    private long faults;
    private volatile Throwable lastFault;

    /**
     * A Collider whose thesis model hands ode4j only the triangles that can shape its force
     * ({@link ForceShapingFaces}): the same force as from every contact, at a small fraction of
     * GIMPACT's cost on finely tessellated figures.
     */
    public Collider(HapticSettings settings) {
        this(settings, true);
    }

    /**
     * A Collider whose thesis model lets ode4j collide every triangle near the cursor, as the
     * thesis does, and filters all the contacts, and whose proxy reads its planes from those
     * contacts: the peer to compare {@link #Collider(HapticSettings)} with.
     */
    public static Collider everyContact(HapticSettings settings) {
        return new Collider(settings, false);
    }

    /**
     * A Collider as {@link #Collider(HapticSettings)}, but whose proxy searches as it did before
     * it swept its moves in closed form: each move sampled every half radius and bisected at a
     * hit, each sample a search of the chunk tree of its own, the planes' runs read in the tree's
     * order behind the looser bounds. The peer the bench measures the proxy against.
     */
    public static Collider sampledProxy(HapticSettings settings) {
        return new Collider(settings, true, false);
    }

    private Collider(HapticSettings settings, boolean selectShapingFaces) {
        this(settings, selectShapingFaces, true);
    }

    private Collider(HapticSettings settings, boolean selectShapingFaces, boolean sweptProxy) {
        this.shaping = selectShapingFaces ? new ForceShapingFaces(FaceNormalFilter.DEFAULT_PARALLEL_DEGREES) : null;
        this.proxy = new VirtualProxy(new Contacts(256), selectShapingFaces ? new ProxySurroundings(true, sweptProxy) : null, sweptProxy);
        this.settings = settings;
        this.stiffness = settings.stiffness();
        this.damping = settings.damping();
        this.maxForce = settings.device().maxForce();
        this.gateThreshold = SMALL_FORCE_FRACTION * settings.device().maxForce();
        this.gate = new ForceGate(gateThreshold, TICKS_TO_ARM);
    }

    public HapticSettings settings() {
        return settings;
    }

    /** Hands over the mesh to feel (null: none); any thread. Taken up at the start of the next tick. */
    public void setModel(CollisionModel next) {
        nextModel.set(next);
    }

    /** Hands over where the mesh sits in the workspace; any thread. Taken up at the start of the next tick. */
    public void setView(ViewTransform view) {
        if (view == null) {
            throw new IllegalArgumentException("view is required");
        }
        nextView = view;
    }

    /**
     * One servo tick: reads the device position, computes the interaction force, writes the force
     * to send. Never throws.
     *
     * @param position the device's position, device frame, m (x, y, z)
     * @param timeNanos the time of the reading, ns, non-decreasing
     * @param forceOut receives the force to send, N
     * @return whether forces are enabled (false: forceOut is zero)
     */
    public boolean tick(double[] position, long timeNanos, double[] forceOut) {
        return tick(position, timeNanos, true, forceOut);
    }

    /**
     * One servo tick, as {@link #tick(double[], long, double[])}, for a device that may not be
     * ready: while {@code deviceReady} is false (an un-homed Falcon) the force is computed but
     * not passed, and once it is ready it is passed only after it has been small for a few ticks.
     */
    public boolean tick(double[] position, long timeNanos, boolean deviceReady, double[] forceOut) {
        try {
            computeForce(position, timeNanos, forceOut);
            if (!(Double.isFinite(forceOut[0]) && Double.isFinite(forceOut[1]) && Double.isFinite(forceOut[2]))) {
                throw new ArithmeticException("non-finite force (" + forceOut[0] + ", " + forceOut[1] + ", " + forceOut[2] + ")");
            }
            double jx = forceOut[0] - lastFx, jy = forceOut[1] - lastFy, jz = forceOut[2] - lastFz;
            double jump = Vec3.length(jx, jy, jz);
            if (editedThisTick) {
                slewTicks = EDIT_SLEW_TICKS;
            }
            if (slewTicks > 0) {
                slewTicks--;
                double limit = 0.5 * gateThreshold;
                if (jump > limit) {
                    double k = limit / jump;
                    forceOut[0] = lastFx + k * jx;
                    forceOut[1] = lastFy + k * jy;
                    forceOut[2] = lastFz + k * jz;
                }
            } else if (swappedThisTick && jump >= gateThreshold) {
                gate.close(); // the new mesh would jerk the handle (it engulfs the cursor): re-arm once the force is small
            }
            lastFx = computed[0] = forceOut[0];
            lastFy = computed[1] = forceOut[1];
            lastFz = computed[2] = forceOut[2];
            gate.apply(forceOut, deviceReady);
            return gate.open();
        } catch (Throwable fault) {
            // Whatever went wrong, the device must not keep pushing: zero now, re-arm from small forces.
            forceOut[0] = forceOut[1] = forceOut[2] = 0;
            computed[0] = computed[1] = computed[2] = 0;
            lastFx = lastFy = lastFz = 0;
            slewTicks = 0;
            gate.close();
            velocity.reset();
            faults++;
            lastFault = fault;
            return false;
        }
    }

    private void computeForce(double[] position, long timeNanos, double[] out) {
        double x = position[0], y = position[1], z = position[2];
        if (!(Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z))) {
            throw new ArithmeticException("non-finite device position (" + x + ", " + y + ", " + z + ")");
        }
        if (!velocity.update(x, y, z, timeNanos)) {
            throw new IllegalStateException("servo time ran backward to " + timeNanos + " ns");
        }
        ViewTransform view = nextView;
        this.view = view;
        double radius = settings.cursorRadius() / view.scale();
        CollisionModel next = nextModel.get();
        boolean swapped = next != model;
        swappedThisTick = swapped;
        // The same figure after a sculpting edit, not a new figure: its force is slewed, not gated.
        editedThisTick = swapped && model != null && next != null && next.lineage() != null
                && next.lineage() == model.lineage();
        if (swapped) {
            model = next;
            if (model != null) {
                proxy.modelChanged(model, radius);
            }
        }
        lastContacts = 0;
        if (model == null) {
            out[0] = out[1] = out[2] = 0;
            return;
        }
        view.toMesh(x, y, z, goal);
        goalKnown = true;
        goalRadius = radius;
        switch (settings.model()) {
            case THESIS -> {
                lastContacts = thesisContacts(model, goal[0], goal[1], goal[2], radius, contacts);
                filter.springVector(model.mesh(), model.sidedness(), contacts, radius, spring);
            }
            case NAIVE -> {
                lastContacts = model.collide(goal[0], goal[1], goal[2], radius, contacts);
                ReportedNormalSum.springVector(contacts, spring);
            }
            case PROXY -> {
                if (proxy.update(model, goal[0], goal[1], goal[2], radius)) {
                    spring[0] = proxy.x() - goal[0];
                    spring[1] = proxy.y() - goal[1];
                    spring[2] = proxy.z() - goal[2];
                } else {
                    spring[0] = spring[1] = spring[2] = 0;
                }
            }
            default -> throw new IllegalStateException("force model " + settings.model());
        }
        view.vectorToDevice(spring[0], spring[1], spring[2], extension);
        SpringDamper.force(extension[0], extension[1], extension[2], velocity.vx(), velocity.vy(), velocity.vz(),
                stiffness, damping, maxForce, out);
    }

    /**
     * Warms the next tick up ({@link org.teddyx.falcon.ServoOp#warmUp}): runs its collision search
     * once more where the tool was at the last tick, on the model the next tick will take (a new
     * one handed over since is met here first), and drops the contacts. Between ticks the idle
     * processor loses the search's code and data from its caches; this reads them back. It changes
     * nothing the force is computed from: the search's result depends on the position and the
     * model alone (the last leaders it keeps only shorten the next search), the contacts go to a
     * buffer of their own, and the tick places the tool sphere again. A fault here is left to the
     * tick, which meets it with its own safety. Servo thread.
     */
    public void warmUp() {
        CollisionModel next = nextModel.get();
        if (next == null || !goalKnown) {
            return;
        }
        try {
            double x = goal[0], y = goal[1], z = goal[2];
            if (settings.model() == ForceModel.THESIS) {
                thesisContacts(next, x, y, z, goalRadius, warmUpContacts);
            } else if (settings.model() == ForceModel.PROXY) {
                proxy.warmUp(next, x, y, z, goalRadius);
            } else {
                next.collide(x, y, z, goalRadius, warmUpContacts);
            }
        } catch (Throwable fault) {
            // The tick that follows meets the same fault and zeroes the force; thrown on, it
            // would remove the servo op for good, where the tick re-arms.
        }
    }

    /**
     * The thesis model's contacts of the tool sphere with {@code m}: those of the triangles that
     * can shape its force, or every contact for the peer; returns their number.
     */
    private int thesisContacts(CollisionModel m, double x, double y, double z, double radius, Contacts out) {
        return shaping != null ? shaping.collide(m, x, y, z, radius, out) : m.collide(x, y, z, radius, out);
    }

    /** The workspace-to-scene mapping the last tick used: the one to draw that tick's cursor with. Servo thread. */
    public ViewTransform view() {
        return view;
    }

    /** Whether the last tick had a mesh to feel. Servo thread. */
    public boolean hasModel() {
        return model != null;
    }

    /** Whether forces are being sent. Servo thread. */
    public boolean forcesEnabled() {
        return gate.open();
    }

    /**
     * Writes the last tick's force before the gate into {@code out}: what the figure pushes with,
     * shown to the user even while it is not sent (zero after a fault). Servo thread.
     */
    public void computedForce(double[] out) {
        System.arraycopy(computed, 0, out, 0, 3);
    }

    /** Contacts ode4j reported in the last tick (penalty models). Servo thread. */
    public int lastContactCount() {
        return lastContacts;
    }

    /** Faults so far. Servo thread. */
    public long faultCount() {
        return faults;
    }

    /** The last fault, or null; any thread. */
    public Throwable lastFault() {
        return lastFault;
    }

    /** Writes the proxy's position (device frame, m) into {@code out}; returns false when it is not placed. Servo thread. */
    public boolean proxyPosition(double[] out) {
        if (!proxy.placed()) {
            return false;
        }
        nextView.toDevice(proxy.x(), proxy.y(), proxy.z(), out);
        return true;
    }
}
