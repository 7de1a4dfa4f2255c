package org.teddyx.haptics;

/**
 * CHAI3D's safety habit: forces reach the device only after the computed force has stayed small
 * for a few ticks in a row, so a device that starts (or resumes after a fault) with its handle
 * inside the figure is not thrown out of it. Until then, and after any fault, it sends zero.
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

    /** Passes {@code force} through, or zeroes it while the gate is closed. */
    void apply(double[] force) {
        if (!open) {
            double f = Math.sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2]);
            smallTicks = f < smallForce ? smallTicks + 1 : 0;
            open = smallTicks >= ticksToArm;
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
