package org.teddyx.testing;

import java.awt.GraphicsEnvironment;
import org.junit.jupiter.api.Assumptions;

/**
 * Tests that need an X display call {@link #require()}: they skip on a machine without one,
 * unless {@code -Dteddyx.requireDisplay=true} (set by the project's test command and CI),
 * where a missing display is a failure, so those tests can never be skipped silently there.
 */
public final class Displays {
    private Displays() {}

    public static void require() {
        boolean have = !GraphicsEnvironment.isHeadless() && System.getenv("DISPLAY") != null;
        if (Boolean.getBoolean("teddyx.requireDisplay")) {
            if (!have) {
                throw new AssertionError("teddyx.requireDisplay is set but there is no X display (DISPLAY="
                        + System.getenv("DISPLAY") + ")");
            }
        } else {
            Assumptions.assumeTrue(have, "no X display; run under xvfb-run or ./teddyx test");
        }
    }
}
