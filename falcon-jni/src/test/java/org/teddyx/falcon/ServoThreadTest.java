package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The native servo thread of the HDAL, through the real library, on the simulated device. */
class ServoThreadTest {
    private HapticDevice device;

    @BeforeEach
    void open() throws HdalException {
        while (HDAL.hdlGetError() != HDAL.HDL_NO_ERROR) {
            // start from an empty error stack
        }
        HdalExtensions.setBlockingTimeoutMillis(2000);
        device = HapticDevice.open("simulated");
        device.start();
    }

    @AfterEach
    void close() {
        device.close();
        assertEquals(0, HdalExtensions.liveServoOps());
        assertEquals(0, HdalExtensions.liveServoOpRefs());
    }

    /** A servo op that counts its calls and returns CONTINUE. */
    static final class Counter extends ServoOp {
        final AtomicLong calls = new AtomicLong();

        @Override
        public int doIt() {
            calls.incrementAndGet();
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
    }

    /**
     * Each tick calls the op once: the op's calls match the loop's own count of its ticks over a
     * thousand of them. How many ticks a second brings, and how many deadlines are missed, depend on
     * the machine: {@code ./teddyx bench servo} measures them.
     */
    @Test
    void theOpIsCalledOncePerTick_asTheLoopCountsItsTicks() throws Exception {
        Counter counter = new Counter();
        device.createServoOp(counter, false);
        // Counts are read on either side of the reset and of the snapshot, so a test thread
        // descheduled between two reads cannot make the op seem to run more or less than ticked.
        long c0Before = counter.calls.get();
        HdalExtensions.resetServoStats();
        long c0After = counter.calls.get();
        assertTrue(Await.until(() -> HdalExtensions.servoStats().ticks() >= 1000), "the loop stopped");
        long c1Before = counter.calls.get();
        ServoStats stats = HdalExtensions.servoStats();
        long c1After = counter.calls.get();
        assertTrue(stats.ticks() >= 1000, stats.toString());
        // One tick may be part-done at each read: its call counted but not yet its tick.
        assertTrue(c1Before - c0After <= stats.ticks() + 1 && stats.ticks() <= c1After - c0Before + 1,
                "op calls " + (c1Before - c0After) + " to " + (c1After - c0Before) + " against ticks " + stats.ticks());
        assertEquals(stats.ticks(), stats.opCalls(), "the loop's own count of op calls: " + stats);
    }

    @Test
    void blockingOpHasRunOnceOnTheServoThreadWhenCreateReturns() throws Exception {
        AtomicInteger calls = new AtomicInteger();
        AtomicReference<Thread> ranOn = new AtomicReference<>();
        double[] seen = new double[3];
        ServoOp snapshot = new ServoOp() {
            @Override
            public int doIt() {
                ranOn.set(Thread.currentThread());
                device.toolPosition(seen);
                calls.incrementAndGet();
                return HDAL.HDL_SERVOOP_CONTINUE; // a blocking op runs once whatever it returns
            }
        };
        int handle = device.createServoOp(snapshot, true);
        assertEquals(1, calls.get());
        assertEquals(handle, snapshot.handle);
        assertNotSame(Thread.currentThread(), ranOn.get());
        assertEquals("HDAL servo", ranOn.get().getName());
        assertTrue(ranOn.get().isDaemon());
        Await.ticks(20);
        assertEquals(1, calls.get());
        assertEquals(0, HdalExtensions.liveServoOps());
    }

    @Test
    void blockingOpThatOutlastsTheTimeoutFailsWithAnErrorNotADeadlock() throws Exception {
        HdalExtensions.setBlockingTimeoutMillis(100);
        // The op runs until the caller has its answer: a caller that waited for the op never gets one.
        java.util.concurrent.CountDownLatch answered = new java.util.concurrent.CountDownLatch(1);
        AtomicInteger finished = new AtomicInteger();
        ServoOp slow = new ServoOp() {
            @Override
            public int doIt() {
                try {
                    answered.await(Await.TIMEOUT_NANOS, java.util.concurrent.TimeUnit.NANOSECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                finished.incrementAndGet();
                return HDAL.HDL_SERVOOP_EXIT;
            }
        };
        HdalException e = assertThrows(HdalException.class, () -> device.createServoOp(slow, true));
        assertEquals(0, finished.get(), "the caller waited for the op rather than the timeout");
        answered.countDown();
        assertEquals(HDAL.HDL_ERROR_INTERNAL, e.code());
        assertTrue(e.getMessage().contains("did not finish within 100 ms"), e.getMessage());
        // The servo thread finishes the call, then frees the op itself.
        assertTrue(Await.until(() -> HdalExtensions.liveServoOpRefs() == 0), HdalExtensions.liveServoOpRefs() + " global refs live");
    }

    @Test
    void blockingOpWithoutARunningServoThreadFailsAtOnce() {
        device.stop();
        Counter never = new Counter();
        HdalException e = assertThrows(HdalException.class, () -> device.createServoOp(never, true));
        assertTrue(e.getMessage().contains("call hdlStart first"), e.getMessage());
        assertEquals(0, never.calls.get());
    }

    @Test
    void blockingOpCreatedOnTheServoThreadFailsInsteadOfWaitingForItself() throws Exception {
        AtomicReference<HdalException> failure = new AtomicReference<>();
        ServoOp nested = new ServoOp() {
            @Override
            public int doIt() {
                try {
                    device.createServoOp(new Counter(), true);
                } catch (HdalException e) {
                    failure.set(e);
                }
                return HDAL.HDL_SERVOOP_EXIT;
            }
        };
        device.createServoOp(nested, true);
        assertTrue(failure.get().getMessage().contains("would wait for itself"), String.valueOf(failure.get()));
    }

    @Test
    void exitRemovesTheOpAfterExactlyThatManyCalls() throws Exception {
        AtomicInteger calls = new AtomicInteger();
        device.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                return calls.incrementAndGet() < 7 ? HDAL.HDL_SERVOOP_CONTINUE : HDAL.HDL_SERVOOP_EXIT;
            }
        }, false);
        assertTrue(Await.until(() -> HdalExtensions.liveServoOps() == 0), "the op is still live after " + calls.get() + " calls");
        Await.ticks(20);
        assertEquals(7, calls.get());
        assertEquals(0, HdalExtensions.liveServoOps());
        assertEquals(0, HdalExtensions.liveServoOpRefs());
    }

    @Test
    void destroyedOpIsNeverStartedAgain() throws Exception {
        Counter counter = new Counter();
        int handle = device.createServoOp(counter, false);
        assertTrue(Await.until(() -> counter.calls.get() > 0), "the op never ran");
        device.destroyServoOp(handle);
        long after = counter.calls.get();
        Await.ticks(30);
        assertTrue(counter.calls.get() <= after + 1, "ran " + (counter.calls.get() - after) + " times after destroy");
        assertTrue(after > 0);
        device.destroyServoOp(handle); // twice is harmless
        assertEquals(0, HdalExtensions.liveServoOpRefs());
    }

    @Test
    void exceptionInDoItIsReportedTheOpRemovedAndTheForceZeroed() throws Exception {
        double[] push = {2, 0, 0};
        ServoOp pusher = new ServoOp() {
            @Override
            public int doIt() {
                device.setToolForce(push);
                return HDAL.HDL_SERVOOP_EXIT;
            }
        };
        device.createServoOp(pusher, true);
        Await.ticks(2);
        double[] written = new double[3];
        HdalExtensions.lastWrittenForce(written);
        assertEquals(2, written[0]);

        AtomicInteger calls = new AtomicInteger();
        IllegalStateException boom = new IllegalStateException("boom");
        Counter survivor = new Counter();
        device.createServoOp(survivor, false);
        int handle = device.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                calls.incrementAndGet();
                throw boom;
            }
        }, false);
        assertTrue(Await.until(() -> calls.get() > 0), "the op never ran");
        Await.ticks(20); // the failed tick's zero force written, and no call after it
        assertEquals(1, calls.get());
        HdalExtensions.lastWrittenForce(written);
        assertEquals(0, written[0]);
        String detail = HdalExtensions.lastErrorDetail();
        assertTrue(detail.contains("servo op " + handle + " threw java.lang.IllegalStateException: boom"), detail);
        assertEquals(HDAL.HDL_ERROR_INTERNAL, HDAL.hdlGetError());
        assertSame(boom, HdalExtensions.takeServoOpException());
        long before = survivor.calls.get();
        assertTrue(Await.until(() -> survivor.calls.get() > before), "the other ops and the loop go on");
        assertEquals(1, HdalExtensions.liveServoOps());
    }

    /** Counts its ticks and warm-ups, and how often a tick came without a warm-up since the last or after two. */
    static final class Warming extends ServoOp {
        final AtomicLong ticks = new AtomicLong(), warmUps = new AtomicLong();
        final AtomicInteger doubled = new AtomicInteger(), threads = new AtomicInteger();
        private volatile Thread servoThread;
        private boolean warmed;

        @Override
        public int doIt() {
            ticks.incrementAndGet();
            servoThread = Thread.currentThread();
            warmed = false;
            return HDAL.HDL_SERVOOP_CONTINUE;
        }

        @Override
        public void warmUp() {
            warmUps.incrementAndGet();
            if (servoThread != null && servoThread != Thread.currentThread()) {
                threads.incrementAndGet();
            }
            if (warmed) {
                doubled.incrementAndGet();
            }
            warmed = true;
        }
    }

    /**
     * An op that overrides warmUp() is called there once before each tick, on the servo thread,
     * and never twice without a tick between; an op that does not override it is not; the loop's
     * statistics count the warm-ups and their time.
     */
    @Test
    void anOpThatOverridesWarmUpIsWarmedUpBeforeEachTickOnTheServoThread() throws Exception {
        Warming warming = new Warming();
        Counter plain = new Counter();
        assertTrue(warming.warmsUp());
        assertFalse(plain.warmsUp());
        device.createServoOp(warming, false);
        device.createServoOp(plain, false);
        Await.ticks(100);
        long w0Before = warming.warmUps.get();
        HdalExtensions.resetServoStats();
        long t0 = warming.ticks.get(), w0 = warming.warmUps.get();
        // However many ticks the thread wakes too late for, some are warmed up: wait for ten of those.
        assertTrue(Await.until(() -> warming.ticks.get() - t0 >= 500 && warming.warmUps.get() - w0 >= 10),
                "ticks " + (warming.ticks.get() - t0) + ", warm-ups " + (warming.warmUps.get() - w0));
        long w1Before = warming.warmUps.get();
        ServoStats stats = HdalExtensions.servoStats();
        long w1After = warming.warmUps.get();
        // Warm-ups first: each is followed by its tick, so read after them the ticks cannot lag.
        long warmUps = warming.warmUps.get() - w0, ticks = warming.ticks.get() - t0;
        assertTrue(ticks >= 500 && warmUps >= 10, "ticks " + ticks + ", warm-ups " + warmUps);
        assertTrue(warmUps <= ticks + 1, "warm-ups " + warmUps + " for " + ticks + " ticks");
        // Every tick is warmed up but those the thread woke too late for (or resting after
        // warm-ups too long): the statistics count each once, with its tick, and the warm-up calls
        // with it: one warming op, one call per warmed tick.
        assertEquals(stats.ticks(), stats.warmedUpTicks() + stats.lateForWarmUp() + stats.restedFromWarmUp(),
                "ticks not accounted for: " + stats);
        assertEquals(stats.warmedUpTicks(), stats.warmUpCalls(), stats.toString());
        assertEquals(0, stats.restedFromWarmUp(), "a quick op's warm-ups rested: " + stats);
        assertEquals(0, warming.doubled.get(), "two warm-ups with no tick between");
        assertEquals(0, warming.threads.get(), "a warm-up off the servo thread");
        // The counters are read on either side of the reset and of the snapshot; one warm-up may
        // be part-done at each read.
        assertTrue(w1Before - w0 <= stats.warmUpCalls() + 1 && stats.warmUpCalls() <= w1After - w0Before + 1,
                stats + " against " + (w1Before - w0) + " to " + (w1After - w0Before) + " warm-ups");
        assertTrue(stats.warmUpNanos() > 0, stats.toString());
        assertTrue(stats.opCalls() >= 2 * stats.warmUpCalls() - 40, "the plain op is not warmed up: " + stats);
    }

    @Test
    void exceptionInWarmUpIsReportedAndTheOpRemovedLikeOneInDoIt() throws Exception {
        IllegalStateException boom = new IllegalStateException("cold");
        AtomicInteger warmUps = new AtomicInteger();
        Counter survivor = new Counter();
        device.createServoOp(survivor, false);
        int handle = device.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                return HDAL.HDL_SERVOOP_CONTINUE;
            }

            @Override
            public void warmUp() {
                warmUps.incrementAndGet();
                throw boom;
            }
        }, false);
        assertTrue(Await.until(() -> warmUps.get() > 0), "never warmed up");
        Await.ticks(20);
        assertEquals(1, warmUps.get());
        String detail = HdalExtensions.lastErrorDetail();
        assertTrue(detail.contains("servo op " + handle + " threw java.lang.IllegalStateException: cold"), detail);
        assertSame(boom, HdalExtensions.takeServoOpException());
        assertEquals(1, HdalExtensions.liveServoOps());
        long before = survivor.calls.get();
        assertTrue(Await.until(() -> survivor.calls.get() > before), "the other ops and the loop go on");
    }

    @Test
    void exceptionInABlockingOpBecomesTheCauseOfTheCreatorsException() {
        IllegalArgumentException cause = new IllegalArgumentException("bad snapshot");
        HdalException e = assertThrows(HdalException.class, () -> device.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                throw cause;
            }
        }, true));
        assertSame(cause, e.getCause());
    }

    @Test
    void startStopCyclesAttachAndDetachTheServoThread() throws Exception {
        Counter counter = new Counter();
        device.createServoOp(counter, false);
        for (int i = 0; i < 30; i++) {
            device.start();
            assertEquals(HDAL.HDAL_ISREADY, waitReady());
            device.stop();
            assertEquals(HDAL.HDAL_SERVO_NOT_STARTED, device.state() & HDAL.HDAL_SERVO_NOT_STARTED);
            assertFalse(servoThreadAlive(), "a stopped servo thread is detached from the JVM");
        }
        long calls = counter.calls.get();
        Thread.sleep(20);
        assertEquals(calls, counter.calls.get(), "a stopped loop runs nothing");
        device.start();
        assertTrue(Await.until(() -> counter.calls.get() > calls), "the op runs again after a restart");
    }

    @Test
    void closingTheLastDeviceStopsTheLoopAndFreesEveryOp() throws Exception {
        for (int i = 0; i < 10; i++) {
            device.createServoOp(new Counter(), false);
        }
        assertEquals(10, HdalExtensions.liveServoOpRefs());
        device.close();
        assertEquals(0, HdalExtensions.liveServoOps());
        assertEquals(0, HdalExtensions.liveServoOpRefs());
        assertFalse(servoThreadAlive());
        assertEquals(HDAL.HDAL_UNINITIALIZED, device.state());
        assertThrows(HdalException.class, () -> device.start());
    }

    private int waitReady() throws InterruptedException {
        Await.until(() -> device.state() == HDAL.HDAL_ISREADY);
        return device.state();
    }

    static boolean servoThreadAlive() {
        return Thread.getAllStackTraces().keySet().stream().anyMatch(t -> t.getName().equals("HDAL servo"));
    }
}
