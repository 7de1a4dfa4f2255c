package org.teddyx.sculpt;

/**
 * Where the tool is and whether it is engaged, handed from the servo thread (or the mouse) to the
 * sculpting thread without a lock and without allocating: a sequence lock, the writer making the
 * count odd while it writes, the reader retrying until it saw an even count that did not change.
 * The servo thread writes on every tick and never waits; the sculpting thread reads when it
 * is ready for its next step.
 *
 * <p>The tool is either a point in the figure's frame (the haptic device's cursor) or a ray the
 * sculpting thread casts onto the surface itself (the mouse in mouse mode).
 */
public final class ToolInput {
    /** What the reader got. */
    public enum Kind {
        /** Nothing engaged the tool. */
        NONE,
        /** A point: the tool's centre, figure frame. */
        POINT,
        /** A ray, origin then direction, figure frame: the tool goes where it meets the surface. */
        RAY
    }

    private volatile int sequence;
    private double x, y, z, dx, dy, dz;
    private int kind;
    private boolean engaged;

    /** The tool's centre (figure frame), engaged or not. One writer at a time. */
    public void publishPoint(double px, double py, double pz, boolean isEngaged) {
        write(Kind.POINT, px, py, pz, 0, 0, 0, isEngaged);
    }

    /** A ray from (ox, oy, oz) along (ux, uy, uz) (figure frame), engaged or not. One writer at a time. */
    public void publishRay(double ox, double oy, double oz, double ux, double uy, double uz, boolean isEngaged) {
        write(Kind.RAY, ox, oy, oz, ux, uy, uz, isEngaged);
    }

    /** The tool is let go of and nowhere. */
    public void release() {
        write(Kind.NONE, 0, 0, 0, 0, 0, 0, false);
    }

    private void write(Kind k, double a, double b, double c, double d, double e, double f, boolean isEngaged) {
        int s = sequence;
        sequence = s + 1; // odd: a write is under way
        x = a;
        y = b;
        z = c;
        dx = d;
        dy = e;
        dz = f;
        kind = k.ordinal();
        engaged = isEngaged;
        sequence = s + 2;
    }

    /**
     * Reads the last state into {@code out} (x, y, z, then the direction for a ray) and returns
     * its kind, or {@link Kind#NONE} when the tool is not engaged.
     */
    public Kind read(double[] out) {
        while (true) {
            int s = sequence;
            if ((s & 1) != 0) {
                Thread.onSpinWait();
                continue;
            }
            double a = x, b = y, c = z, d = dx, e = dy, f = dz;
            int k = kind;
            boolean on = engaged;
            if (sequence == s) {
                out[0] = a;
                out[1] = b;
                out[2] = c;
                out[3] = d;
                out[4] = e;
                out[5] = f;
                return on ? Kind.values()[k] : Kind.NONE;
            }
        }
    }
}
