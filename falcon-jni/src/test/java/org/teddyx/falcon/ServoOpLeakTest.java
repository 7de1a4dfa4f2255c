package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.ref.WeakReference;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * Global references to servo ops: none is left behind, counted two ways: by the native counter,
 * and independently by the garbage collector, which can only collect an op whose global
 * reference was deleted.
 */
class ServoOpLeakTest {
    private HapticDevice device;

    @BeforeEach
    void open() throws HdalException {
        HdalExtensions.setBlockingTimeoutMillis(5000);
        device = HapticDevice.open("simulated");
        device.start();
    }

    @AfterEach
    void close() {
        device.close();
    }

    static final class Nop extends ServoOp {
        @Override
        public int doIt() {
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
    }

    @Test
    void hundredThousandCreateDestroyCyclesLeaveNoGlobalRefBehind() throws Exception {
        List<WeakReference<ServoOp>> sample = new ArrayList<>();
        for (int i = 0; i < 100_000; i++) {
            Nop op = new Nop();
            int handle = device.createServoOp(op, false);
            if (i % 1000 == 0) {
                sample.add(new WeakReference<>(op));
            }
            device.destroyServoOp(handle);
        }
        // An op destroyed while it ran is freed at the end of that tick.
        assertTrue(Await.until(() -> HdalExtensions.liveServoOps() == 0 && HdalExtensions.liveServoOpRefs() == 0),
                HdalExtensions.liveServoOps() + " ops, " + HdalExtensions.liveServoOpRefs() + " global refs live");
        assertAllCollected(sample);
    }

    @Test
    void opsThatExitOrThrowAreCollectable() throws Exception {
        List<WeakReference<ServoOp>> sample = new ArrayList<>();
        for (int i = 0; i < 200; i++) {
            ServoOp op = i % 2 == 0
                    ? new ServoOp() {
                        @Override
                        public int doIt() {
                            return HDAL.HDL_SERVOOP_EXIT;
                        }
                    }
                    : new ServoOp() {
                        @Override
                        public int doIt() {
                            throw new UnsupportedOperationException("thrown on purpose");
                        }
                    };
            sample.add(new WeakReference<>(op));
            device.createServoOp(op, false);
        }
        // An op leaves the live count at the end of its tick, and its global ref just after.
        Await.until(() -> HdalExtensions.liveServoOps() == 0 && HdalExtensions.liveServoOpRefs() == 0);
        while (HDAL.hdlGetError() != HDAL.HDL_NO_ERROR) {
            // the throwing ops' errors
        }
        HdalExtensions.takeServoOpException(); // the kept exception holds no op, but drop it anyway
        assertEquals(0, HdalExtensions.liveServoOpRefs());
        assertAllCollected(sample);
    }

    @Test
    void concurrentCallersCreateAndDestroySafely() throws Exception {
        int threads = 6;
        int cycles = 3000;
        AtomicInteger blockingRuns = new AtomicInteger();
        AtomicInteger blockingCreated = new AtomicInteger();
        ConcurrentLinkedQueue<Throwable> failures = new ConcurrentLinkedQueue<>();
        CountDownLatch go = new CountDownLatch(1);
        List<Thread> workers = new ArrayList<>();
        for (int t = 0; t < threads; t++) {
            final int id = t;
            Thread w = new Thread(() -> {
                try {
                    go.await();
                    for (int i = 0; i < cycles; i++) {
                        int handle = device.createServoOp(new Nop(), false);
                        if (i % 100 == id) {
                            device.createServoOp(new ServoOp() {
                                @Override
                                public int doIt() {
                                    blockingRuns.incrementAndGet();
                                    return HDAL.HDL_SERVOOP_EXIT;
                                }
                            }, true);
                            blockingCreated.incrementAndGet();
                        }
                        device.destroyServoOp(handle);
                    }
                } catch (Throwable e) {
                    failures.add(e);
                }
            }, "caller-" + t);
            workers.add(w);
            w.start();
        }
        go.countDown();
        for (Thread w : workers) {
            w.join(60_000);
        }
        assertTrue(failures.isEmpty(), () -> "callers failed: " + failures);
        assertEquals(threads * (cycles / 100), blockingCreated.get());
        assertEquals(blockingCreated.get(), blockingRuns.get(), "every blocking op ran exactly once");
        assertTrue(Await.until(() -> HdalExtensions.liveServoOps() == 0 && HdalExtensions.liveServoOpRefs() == 0),
                HdalExtensions.liveServoOps() + " ops, " + HdalExtensions.liveServoOpRefs() + " global refs live");
    }

    static void assertAllCollected(List<WeakReference<ServoOp>> sample) throws InterruptedException {
        for (int attempt = 0; attempt < 20 && sample.stream().anyMatch(r -> r.get() != null); attempt++) {
            System.gc();
            Thread.sleep(20);
        }
        for (WeakReference<ServoOp> r : sample) {
            assertNull(r.get(), "a servo op is still strongly reachable: its global ref leaked");
        }
    }
}
