package org.teddyx.haptics;

/**
 * The device's velocity for the damper: finite differences of successive positions, smoothed by a
 * first-order low-pass filter because differentiating a quantised encoder position amplifies its
 * noise.
 */
final class VelocityEstimator {
    private final double timeConstant;
    private boolean primed;
    private long lastTime;
    private double lx, ly, lz, vx, vy, vz;

    /** @param cutoffHz the filter's cutoff frequency */
    VelocityEstimator(double cutoffHz) {
        timeConstant = 1 / (2 * Math.PI * cutoffHz);
    }

    void reset() {
        primed = false;
        vx = vy = vz = 0;
    }

    /** Feeds a position (m) at a time (ns); returns false when time ran backward (a fault). */
    boolean update(double x, double y, double z, long timeNanos) {
        if (!primed) {
            primed = true;
        } else {
            long dtNanos = timeNanos - lastTime;
            if (dtNanos < 0) {
                return false;
            }
            if (dtNanos == 0) {
                return true; // the same sample twice: nothing new to learn
            }
            double dt = dtNanos * 1e-9;
            double a = dt / (dt + timeConstant);
            vx += a * ((x - lx) / dt - vx);
            vy += a * ((y - ly) / dt - vy);
            vz += a * ((z - lz) / dt - vz);
        }
        lastTime = timeNanos;
        lx = x;
        ly = y;
        lz = z;
        return true;
    }

    double vx() {
        return vx;
    }

    double vy() {
        return vy;
    }

    double vz() {
        return vz;
    }
}
