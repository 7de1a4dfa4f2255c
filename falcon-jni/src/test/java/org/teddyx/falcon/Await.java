package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.BooleanSupplier;

/**
 * Waits for what the servo thread does, up to a deadline, instead of sleeping a fixed time that a
 * loaded machine can outlast.
 */
final class Await {
    /** Long enough for any machine that still runs the loop; a test that fails waits this long once. */
    static final long TIMEOUT_NANOS = 60_000_000_000L;

    private Await() {
    }

    /** Whether {@code done} became true within the deadline, polling it every millisecond. */
    static boolean until(BooleanSupplier done) throws InterruptedException {
        long deadline = System.nanoTime() + TIMEOUT_NANOS;
        while (!done.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                return false;
            }
            Thread.sleep(1);
        }
        return true;
    }

    /**
     * Waits until the native loop has recorded {@code n} more ticks. Each tick is recorded after its
     * forces are written, so whatever the ticks before the call commanded is on the device after it.
     */
    static void ticks(int n) throws InterruptedException {
        long until = HdalExtensions.servoStats().ticks() + n;
        assertTrue(until(() -> HdalExtensions.servoStats().ticks() >= until), "the servo loop ran no " + n + " ticks");
    }
}
