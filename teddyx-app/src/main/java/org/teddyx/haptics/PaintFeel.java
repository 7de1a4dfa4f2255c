package org.teddyx.haptics;

import org.teddyx.mesh.Vec3;

/**
 * What painting feels like: a light touch with a little drag, not the clay's full resistance. The
 * surface pushes back along its normal with a fraction ({@link #LIGHTNESS}) of the contact
 * stiffness, so the brush rests on the clay without digging in, and Coulomb friction
 * ({@link #FRICTION} times that push) opposes the brush's sliding, so a stroke is felt dragging
 * over the surface. Below {@link #STICK_SPEED} the friction fades in proportion to the speed
 * (a viscous stick zone), so a brush held still does not chatter between directions. Allocates
 * nothing: it runs on the servo thread.
 */
public final class PaintFeel {
    /** The paint contact's stiffness as a fraction of the clay's. */
    public static final double LIGHTNESS = 0.3;
    /** The friction coefficient: the drag as a fraction of the push. */
    public static final double FRICTION = 0.3;
    /** Sliding speed, m/s, below which friction fades with the speed instead of flipping direction. */
    public static final double STICK_SPEED = 0.01;

    private PaintFeel() {}

    /**
     * Writes the force (N, device frame) on a brush pressed {@code depth} metres into a surface of
     * outward unit {@code normal}, moving at {@code velocity} m/s, into {@code out}; zero when it
     * does not touch ({@code depth <= 0}).
     *
     * @param stiffness the clay's contact stiffness, N/m ({@link HapticSettings#stiffness})
     */
    public static void force(double[] normal, double depth, double[] velocity, double stiffness, double[] out) {
        if (!(depth > 0)) {
            out[0] = out[1] = out[2] = 0;
            return;
        }
        double push = LIGHTNESS * stiffness * depth;
        double vn = Vec3.dot(velocity[0], velocity[1], velocity[2], normal[0], normal[1], normal[2]);
        double tx = velocity[0] - vn * normal[0], ty = velocity[1] - vn * normal[1], tz = velocity[2] - vn * normal[2];
        double speed = Vec3.length(tx, ty, tz);
        double drag = speed == 0 ? 0 : FRICTION * push / Math.max(speed, STICK_SPEED);
        out[0] = push * normal[0] - drag * tx;
        out[1] = push * normal[1] - drag * ty;
        out[2] = push * normal[2] - drag * tz;
    }
}
