package org.teddyx.falcon.examples;

import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.HdalException;
import org.teddyx.falcon.ServoOp;

/** A virtual wall at x = 1 cm, felt through a servo op on the simulated Falcon (docs/jni.md). */
public final class VirtualWall extends ServoOp {
    static final double WALL_X = 0.01;    // m: the wall's face; the wall fills x > WALL_X
    static final double STIFFNESS = 500;  // N/m: it pushes back 0.5 N for each mm inside it
    static final double HAND = 1.0;       // N along +x: the simulated grip has no hand, so we push it

    final HapticDevice device;
    final double[] position = new double[3];
    final double[] force = new double[3]; // reused every tick: a servo op should not allocate
    double wallForce;
    int ticksLeft;
    final CountDownLatch done = new CountDownLatch(1);

    VirtualWall(HapticDevice device, int ticks) {
        this.device = device;
        this.ticksLeft = ticks;
    }

    /** Called by the servo thread once a millisecond: read the device, compute the force, send it. */
    @Override
    public int doIt() {
        device.toolPosition(position);
        double depth = position[0] - WALL_X;            // how far into the wall the tool is
        wallForce = depth > 0 ? -STIFFNESS * depth : 0; // a spring pushing it out; nothing outside
        force[0] = wallForce + HAND;                    // on a real Falcon: force[0] = wallForce
        device.setToolForce(force);
        if (--ticksLeft > 0) {
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
        done.countDown();
        return HDAL.HDL_SERVOOP_EXIT;                   // and the loop lets go of the op
    }

    /** Runs the wall for {@code args[0]} servo ticks (default 2000), then prints where the tool settled. */
    public static void main(String[] args) throws HdalException, InterruptedException {
        int ticks = args.length > 0 ? Integer.parseInt(args[0]) : 2000;
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();                             // the 1 kHz servo thread
            VirtualWall wall = new VirtualWall(device, ticks);
            device.createServoOp(wall, false);          // non-blocking: runs every tick until EXIT
            if (!wall.done.await(60, TimeUnit.SECONDS)) {
                throw new IllegalStateException("the servo loop stopped");
            }
            System.out.printf(Locale.ROOT, "after %d ticks: %.1f mm into the wall, which pushes back %.2f N%n",
                    ticks, (wall.position[0] - WALL_X) * 1000, Math.abs(wall.wallForce));
        }                                               // close: zero force, the servo thread stops
    }
}
