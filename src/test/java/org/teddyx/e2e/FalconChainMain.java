package org.teddyx.e2e;

import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.teddyx.falcon.Devices;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.HdalExtensions;
import org.teddyx.falcon.ServoOp;

/**
 * The application side of {@link FalconChainTest}, run in a child JVM against the emulated Falcon:
 * opens the Falcon (loading the firmware file given as the argument), waits for the arms to be
 * homed, runs a Java servo op that holds the grip on a spring, and keeps running after the Falcon
 * is pulled out. Prints what it saw as key=value lines.
 */
public final class FalconChainMain {
    private FalconChainMain() {}

    public static void main(String[] args) throws Exception {
        try (HapticDevice falcon = HapticDevice.open("falcon:firmware=" + args[0])) {
            falcon.start();
            long t0 = System.nanoTime();
            while ((falcon.state() & HDAL.HDAL_NOT_CALIBRATED) != 0 && System.nanoTime() - t0 < 20_000_000_000L) {
                Thread.sleep(5);
            }
            System.out.println("homed=" + ((falcon.state() & HDAL.HDAL_NOT_CALIBRATED) == 0));
            Thread.sleep(100); // zero force for a while: the driver lets forces through after a calm start

            AtomicLong calls = new AtomicLong();
            AtomicBoolean failed = new AtomicBoolean();
            double[] lastForce = new double[3];
            double[] lastPosition = new double[3];
            falcon.createServoOp(new ServoOp() {
                final double[] p = new double[3];
                final double[] f = new double[3];

                @Override
                public int doIt() {
                    calls.incrementAndGet();
                    falcon.toolPosition(p);
                    // A 150 N/m spring towards a point 1 cm right of the centre.
                    f[0] = -150 * (p[0] - 0.01);
                    f[1] = -150 * p[1];
                    f[2] = -150 * (p[2] - 0.125);
                    falcon.setToolForce(f);
                    if (!failed.get()) {
                        synchronized (lastForce) {
                            System.arraycopy(f, 0, lastForce, 0, 3);
                            System.arraycopy(p, 0, lastPosition, 0, 3);
                        }
                    }
                    return HDAL.HDL_SERVOOP_CONTINUE;
                }
            }, false);
            // The ticks from here on, one op call each. The calls are read on either side of the
            // reset here and of the snapshot below, so that a descheduled main thread cannot make
            // them seem to differ from the ticks.
            long callsBeforeReset = calls.get();
            HdalExtensions.resetServoStats();
            long callsAfterReset = calls.get();

            String failure = null;
            t0 = System.nanoTime();
            while (failure == null && System.nanoTime() - t0 < 60_000_000_000L) {
                Thread.sleep(5);
                failure = Devices.failure();
            }
            failed.set(true);
            long callsBefore = calls.get();
            long ticks = HdalExtensions.servoStats().ticks();
            long callsAtFailure = calls.get();
            // The loop goes on: wait for it to call the op a while longer, however loaded the machine.
            long deadline = System.nanoTime() + 10_000_000_000L;
            while (calls.get() - callsAtFailure <= 20 && System.nanoTime() < deadline) {
                Thread.sleep(5);
            }
            double[] written = new double[3];
            HdalExtensions.lastWrittenForce(written);
            int error = HDAL.hdlGetError();
            synchronized (lastForce) {
                System.out.println(String.format(Locale.ROOT, "lastForce=%.6f %.6f %.6f", lastForce[0], lastForce[1], lastForce[2]));
                System.out.println(String.format(Locale.ROOT, "lastPosition=%.6f %.6f %.6f",
                        lastPosition[0], lastPosition[1], lastPosition[2]));
            }
            System.out.println("calls=" + callsAtFailure);
            System.out.println("callsWithinTicks=" + (callsBefore - callsAfterReset));
            System.out.println("callsAroundTicks=" + (callsAtFailure - callsBeforeReset));
            System.out.println("ticks=" + ticks);
            System.out.println("callsAfterFailure=" + (calls.get() - callsAtFailure));
            System.out.println("failure=" + failure);
            System.out.println("error=0x" + Integer.toHexString(error));
            System.out.println(String.format(Locale.ROOT, "writtenAfterFailure=%.6f %.6f %.6f", written[0], written[1], written[2]));
        }
        System.out.println("closed=true");
    }
}
