package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/** The pure-Java servo loop keeps the native loop's contract, one tick at a time. */
class StubServoLoopTest {
    private final StubServoLoop loop = new StubServoLoop();

    @Test
    void eachTickReadsTheToolRunsEveryOpOnceInOrderAndSendsTheForce() throws HdalException {
        List<String> order = new ArrayList<>();
        double[] p = new double[3];
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                order.add("spring");
                loop.toolPosition(p);
                loop.setToolForce(new double[] {-100 * p[0], -100 * p[1], -100 * p[2]});
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        }, false);
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                order.add("second");
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        }, false);
        loop.moveTool(0.01, -0.02, 0);
        loop.tick();
        double[] f = new double[3];
        loop.lastForce(f);
        assertArrayEquals(new double[] {-1, 2, 0}, f, 1e-12);
        assertEquals(List.of("spring", "second"), order);
        loop.ticks(3);
        assertEquals(8, order.size());
        assertEquals(4, loop.tickCount());
    }

    @Test
    void exitRemovesTheOpAfterExactlyThatManyTicks() throws HdalException {
        AtomicInteger calls = new AtomicInteger();
        int handle = loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                return calls.incrementAndGet() < 3 ? HDAL.HDL_SERVOOP_CONTINUE : HDAL.HDL_SERVOOP_EXIT;
            }
        }, false);
        assertTrue(handle > 0);
        loop.ticks(10);
        assertEquals(3, calls.get());
        assertEquals(0, loop.liveServoOps());
    }

    @Test
    void aThrowingOpIsRemovedAndThatTicksForceIsZero() throws HdalException {
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                loop.setToolForce(new double[] {3, 0, 0});
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        }, false);
        RuntimeException boom = new RuntimeException("boom");
        AtomicInteger calls = new AtomicInteger();
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                calls.incrementAndGet();
                throw boom;
            }
        }, false);
        loop.tick();
        double[] f = new double[3];
        loop.lastForce(f);
        assertArrayEquals(new double[] {0, 0, 0}, f);
        assertSame(boom, loop.takeServoOpException());
        assertNull(loop.takeServoOpException());
        loop.tick();
        loop.lastForce(f);
        assertArrayEquals(new double[] {3, 0, 0}, f);
        assertEquals(1, calls.get());
        assertEquals(1, loop.liveServoOps());
    }

    @Test
    void eachTickWarmsUpTheOpsThatWarmUpBeforeRunningAnyOp() throws HdalException {
        List<String> calls = new ArrayList<>();
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                calls.add("tick a");
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        }, false);
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                calls.add("tick b");
                return HDAL.HDL_SERVOOP_CONTINUE;
            }

            @Override
            public void warmUp() {
                calls.add("warm b");
            }
        }, false);
        loop.ticks(2);
        assertEquals(List.of("warm b", "tick a", "tick b", "warm b", "tick a", "tick b"), calls);
    }

    @Test
    void anOpWhoseWarmUpThrowsIsRemovedBeforeItsTick() throws HdalException {
        RuntimeException boom = new RuntimeException("cold");
        AtomicInteger ticks = new AtomicInteger();
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                ticks.incrementAndGet();
                loop.setToolForce(new double[] {3, 0, 0});
                return HDAL.HDL_SERVOOP_CONTINUE;
            }

            @Override
            public void warmUp() {
                throw boom;
            }
        }, false);
        loop.tick();
        assertEquals(0, ticks.get());
        assertSame(boom, loop.takeServoOpException());
        assertEquals(0, loop.liveServoOps());
        double[] f = new double[3];
        loop.lastForce(f);
        assertArrayEquals(new double[] {0, 0, 0}, f);
    }

    @Test
    void forcesAreClampedToTheDeviceMaximum() throws HdalException {
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                loop.setToolForce(new double[] {0, 0, -80});
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        }, false);
        loop.tick();
        double[] f = new double[3];
        loop.lastForce(f);
        assertArrayEquals(new double[] {0, 0, -loop.capabilities().maxForce()}, f);
    }

    @Test
    void aBlockingOpRunsOnTheNextTickWhileItsCreatorWaits() throws Exception {
        AtomicReference<Thread> ranOn = new AtomicReference<>();
        AtomicReference<Object> result = new AtomicReference<>();
        Thread creator = new Thread(() -> {
            try {
                result.set(loop.createServoOp(new ServoOp() {
                    @Override
                    public int doIt() {
                        ranOn.set(Thread.currentThread());
                        return HDAL.HDL_SERVOOP_CONTINUE;
                    }
                }, true));
            } catch (HdalException e) {
                result.set(e);
            }
        });
        creator.start();
        while (loop.liveServoOps() == 0) {
            Thread.onSpinWait();
        }
        loop.tick();
        creator.join(5000);
        assertTrue(result.get() instanceof Integer, String.valueOf(result.get()));
        assertSame(Thread.currentThread(), ranOn.get());
        assertEquals(0, loop.liveServoOps());
    }

    @Test
    void aBlockingOpWithNoTickTimesOutAndOneFromInsideATickFailsAtOnce() throws HdalException {
        loop.setBlockingTimeoutMillis(20);
        HdalException timeout = assertThrows(HdalException.class, () -> loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                return HDAL.HDL_SERVOOP_EXIT;
            }
        }, true));
        assertTrue(timeout.getMessage().contains("did not run within 20 ms"), timeout.getMessage());
        assertEquals(0, loop.liveServoOps());

        AtomicReference<HdalException> nested = new AtomicReference<>();
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                try {
                    loop.createServoOp(this, true);
                } catch (HdalException e) {
                    nested.set(e);
                }
                return HDAL.HDL_SERVOOP_EXIT;
            }
        }, false);
        loop.tick();
        assertTrue(nested.get().getMessage().contains("would wait for itself"));
    }

    @Test
    void anOpDestroyedByAnEarlierOpInTheSameTickDoesNotRun() throws HdalException {
        AtomicInteger victimCalls = new AtomicInteger();
        ServoOp victim = new ServoOp() {
            @Override
            public int doIt() {
                victimCalls.incrementAndGet();
                return HDAL.HDL_SERVOOP_CONTINUE;
            }
        };
        loop.createServoOp(new ServoOp() {
            @Override
            public int doIt() {
                loop.destroyServoOp(victim.handle);
                return HDAL.HDL_SERVOOP_EXIT;
            }
        }, false);
        loop.createServoOp(victim, false);
        loop.ticks(3);
        assertEquals(0, victimCalls.get());
        assertEquals(0, loop.liveServoOps());
    }

    @Test
    void theStubAndTheNativeDeviceAreInterchangeableServoLoops() throws HdalException {
        ServoLoop[] loops = {loop, HapticDevice.open("simulated")};
        try {
            for (ServoLoop l : loops) {
                assertEquals(8, l.capabilities().maxForce());
                assertEquals(0.06, l.capabilities().workspace().maxX() - l.capabilities().workspace().minX(), 1e-12);
            }
        } finally {
            ((HapticDevice) loops[1]).close();
        }
    }
}
