package org.teddyx.haptics;

import org.teddyx.mesh.Vec3;

/**
 * CHAI3D's safety habit: forces reach the device only after the computed force has stayed small
 * for a few ticks in a row, so a device that starts (or resumes after a fault) with its handle
 * inside the figure is not thrown out of it. Until then, and after any fault, it sends zero.
 *
 * <p>The one place that arms the force: the {@link Collider} owns it and tells it whether the
 * device is ready (a Falcon that is not homed does not know where its arms are); the servo op
 * sends what it passes, and the native driver arms nothing of its own (docs/haptics.md, "Force safety").
 */
final class ForceGate {
    private final double smallForce;
    private final int ticksToArm;
    private int smallTicks;
    private boolean open;

    /**
     * @param smallForce forces below this (N) count as small
     * @param ticksToArm consecutive small ticks before forces are sent
     */
    ForceGate(double smallForce, int ticksToArm) {
        this.smallForce = smallForce;
        this.ticksToArm = ticksToArm;
    }

    /** Passes {@code force} through, or zeroes it while the gate is closed; for a device that is ready. */
    void apply(double[] force) {
        apply(force, true);
    }

    /**
     * Passes {@code force} through, or zeroes it while the gate is closed. A device that is not
     * ready closes the gate: it arms again only after the force has been small for the ticks to
     * arm once the device is ready.
     */
    void apply(double[] force, boolean deviceReady) {
        if (!deviceReady) {
            close();
        } else if (!open) {
            double f = Vec3.length(force[0], force[1], force[2]);
            smallTicks = f < smallForce ? smallTicks + 1 : 0;
            open = smallTicks >= ticksToArm;
        }
        if (!open) {
            force[0] = force[1] = force[2] = 0;
        }
    }

    /** Closes the gate: a fault, a shutdown, or a new mesh that engulfs the cursor. */
    void close() {
        open = false;
        smallTicks = 0;
    }

    boolean open() {
        return open;
    }
}
