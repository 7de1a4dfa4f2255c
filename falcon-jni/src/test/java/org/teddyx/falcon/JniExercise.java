package org.teddyx.falcon;

import java.util.concurrent.atomic.AtomicInteger;

/**
 * Runs every JNI path of the binding once or more (device calls, non-blocking, blocking, exiting,
 * throwing and destroyed servo ops, start/stop, errors), for {@link CheckJniTest} to run in a
 * JVM started with {@code -Xcheck:jni}. Exits 0 when every op behaved.
 */
final class JniExercise {
    private JniExercise() {}

    public static void main(String[] args) throws Exception {
        AtomicInteger calls = new AtomicInteger();
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            double[] p = new double[3];
            double[] f = {0.1, 0, 0};
            int handle = device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    device.toolPosition(p);
                    device.setToolForce(f);
                    device.toolButtons();
                    calls.incrementAndGet();
                    return HDAL.HDL_SERVOOP_CONTINUE;
                }

                @Override
                public void warmUp() {
                    device.toolPosition(p); // the warm-up upcall, under the checks too
                }
            }, false);
            device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    return calls.get() > 50 ? HDAL.HDL_SERVOOP_EXIT : HDAL.HDL_SERVOOP_CONTINUE;
                }
            }, false);
            for (int i = 0; i < 50; i++) {
                device.createServoOp(new ServoOp() {
                    @Override
                    public int doIt() {
                        return HDAL.HDL_SERVOOP_EXIT;
                    }
                }, true);
            }
            device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    throw new IllegalStateException("thrown on purpose under -Xcheck:jni");
                }
            }, false);
            device.createServoOp(new ServoOp() {
                @Override
                public int doIt() {
                    return HDAL.HDL_SERVOOP_CONTINUE;
                }

                @Override
                public void warmUp() {
                    throw new IllegalStateException("thrown from a warm-up on purpose under -Xcheck:jni");
                }
            }, false);
            Thread.sleep(100);
            HdalExtensions.takeServoOpException();
            for (int i = 0; i < 5; i++) {
                device.stop();
                device.start();
            }
            for (int i = 0; i < 1000; i++) {
                device.destroyServoOp(device.createServoOp(new ServoOp() {
                    @Override
                    public int doIt() {
                        return HDAL.HDL_SERVOOP_CONTINUE;
                    }
                }, false));
            }
            HdalExtensions.callDoIt(new ServoOp() {
                @Override
                public int doIt() {
                    return HDAL.HDL_SERVOOP_CONTINUE;
                }
            }, 1000);
            HdalExtensions.servoStats();
            long[] info = new long[1];
            for (int request : new int[] {HDAL.HDL_HDAL, HDAL.HDL_DEVICE, HDAL.HDL_GRIP}) {
                HDAL.hdlGetVersion(request, info);
                HDAL.HDL_MAJOR_VERSION(info[0]);
                HDAL.HDL_MINOR_VERSION(info[0]);
                HDAL.HDL_BUILD_VERSION(info[0]);
            }
            device.destroyServoOp(handle);
            try {
                HapticDevice.open("simulated:replay=/nonexistent/track.txt").close();
            } catch (HdalException expected) {
                // the error path
            }
        }
        boolean ok = calls.get() > 50 && HdalExtensions.liveServoOpRefs() == 0;
        System.out.println("calls " + calls.get() + ", live refs " + HdalExtensions.liveServoOpRefs());
        System.exit(ok ? 0 : 1);
    }
}
