package org.teddyx.feel;

import org.teddyx.mesh.Vec3;
import org.teddyx.render.CursorSnapshot;

/**
 * One servo tick as the graphics thread (or the headless command) sees it: where the device is,
 * where its cursor is on the figure, the force, the loop's rate and the running force statistics.
 * Immutable; made on the reading thread from what the servo thread last published.
 *
 * @param ticks servo ticks run by this session
 * @param seconds the tick's time on the servo clock since the session started, s
 * @param deviceX the device's position, device frame, m
 * @param cursorX the device point (the tool's centre) in figure (mesh) coordinates
 * @param cursorRadius the cursor's radius in figure units
 * @param forceX the force the Collider computed, device frame, N (sent only when {@code sending})
 * @param meshForceX the same force turned into the figure's frame, for the arrow drawn on the figure
 * @param maxForce the device's maximum force, N
 * @param sending whether the force reached the device (the device is ready and outputs force)
 * @param hdalState the device's HDAL state bits ({@code HDAL_ISREADY} is 0)
 * @param rateHz servo ticks per second over the last fifth of a second
 * @param readyTicks ticks with the device ready
 * @param contactTicks ready ticks with a non-zero force
 * @param contactForceSum the sum of the force magnitudes over the contact ticks, N
 * @param peakForce the largest force magnitude sent, N
 * @param proxyX where the tool touches the figure, in figure coordinates: the tool's centre moved
 *        out of the surface (the god object's proxy, or the penalty spring's rest); the device
 *        point itself when nothing is touched
 */
public record FeelSnapshot(long ticks, double seconds, double deviceX, double deviceY, double deviceZ,
                           double cursorX, double cursorY, double cursorZ, double cursorRadius,
                           double forceX, double forceY, double forceZ,
                           double meshForceX, double meshForceY, double meshForceZ, double maxForce,
                           boolean sending, int hdalState, double rateHz,
                           long readyTicks, long contactTicks, double contactForceSum, double peakForce,
                           double proxyX, double proxyY, double proxyZ) {

    /** The magnitude of the computed force, N. */
    public double forceMagnitude() {
        return Vec3.length(forceX, forceY, forceZ);
    }

    /** What the device's state asks of the user. */
    public DeviceReadiness readiness() {
        return DeviceReadiness.of(hdalState);
    }

    /** The mean force magnitude over the ticks in contact, N (0 when there were none). */
    public double meanContactForce() {
        return contactTicks == 0 ? 0 : contactForceSum / contactTicks;
    }

    /** The fraction of the ready ticks in contact with the figure. */
    public double contactFraction() {
        return readyTicks == 0 ? 0 : (double) contactTicks / readyTicks;
    }

    /**
     * What the viewer draws: the cursor where the tool touches the figure (so it never sinks in),
     * the device point as its ghost, and the force as an arrow in the figure's frame.
     */
    public CursorSnapshot cursor() {
        return new CursorSnapshot(proxyX, proxyY, proxyZ, cursorRadius, meshForceX, meshForceY, meshForceZ, maxForce,
                forceMagnitude() > 0, cursorX, cursorY, cursorZ);
    }
}
