package org.teddyx.sculpt;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.teddyx.mesh.TriangleMesh;

/**
 * Strokes of the mouse tool on a figure, driven through a {@link SculptSession} on counted steps
 * of {@link SculptWorker#STEP_NANOS} (a fake clock: the worker's pace, no timing), as the window's
 * mouse mode makes them: a ray under the pointer, cast onto the surface by the session.
 *
 * <ul>
 *   <li>a <em>groove</em>: straight down onto the figure's thickest part, dragged across it over
 *       five tool radii in 100 steps;
 *   <li>a <em>press</em>: held still on the thickest part for 40 steps, digging (or raising) a well;
 *   <li>a <em>side</em> press: held for 40 steps on the rim, the ray coming in flat from outside,
 *       where the figure turns most.
 * </ul>
 */
public final class SculptStrokes {
    /** How the pointer moves. */
    public enum Kind { GROOVE, PRESS, SIDE }

    /**
     * One stroke: the tool (radius as a fraction of the figure's bounding radius, as the window's
     * Larger / Smaller set it; strength in radii a second) and where it goes ({@code angle}
     * turns the groove and picks the side).
     */
    public record Stroke(Kind kind, ToolMode mode, double radiusFraction, double strength, double angle) {
        public String describe() {
            return String.format(Locale.ROOT, "%s %s r=%.2f s=%.1f a=%.2f", mode == ToolMode.CARVE ? "carve" : "extrude",
                    kind.name().toLowerCase(Locale.ROOT), radiusFraction, strength, angle);
        }
    }

    static final int GROOVE_STEPS = 100, PRESS_STEPS = 40;

    private SculptStrokes() {}

    /** Every kind, mode, radius and strength given, with an angle from {@code seed}. */
    public static List<Stroke> grid(double[] radii, double[] strengths, long seed) {
        Random random = new Random(seed);
        List<Stroke> out = new ArrayList<>();
        for (Kind kind : Kind.values()) {
            for (ToolMode mode : ToolMode.values()) {
                for (double r : radii) {
                    for (double s : strengths) {
                        out.add(new Stroke(kind, mode, r, s, 2 * Math.PI * random.nextDouble()));
                    }
                }
            }
        }
        return out;
    }

    /** The figure's bounding radius (half its bounding box's diagonal), as the window sizes the tool by. */
    public static double boundingRadius(TriangleMesh figure) {
        double[] b = figure.bounds();
        return Math.sqrt((b[3] - b[0]) * (b[3] - b[0]) + (b[4] - b[1]) * (b[4] - b[1]) + (b[5] - b[2]) * (b[5] - b[2])) / 2;
    }

    /**
     * Runs {@code stroke} on the session from step {@code now} (nanoseconds of the fake clock) and
     * lets go; returns the clock after it. {@code afterStep} sees the session after every step.
     */
    public static long run(SculptSession session, ToolInput input, TriangleMesh figure, Stroke stroke, long now,
            Runnable afterStep) {
        double radius = stroke.radiusFraction() * boundingRadius(figure);
        session.setTool(new SphereTool(stroke.mode(), radius, stroke.strength()));
        double[] top = thickest(figure);
        double[] b = figure.bounds();
        double above = b[5] + 1 + radius;
        double cos = Math.cos(stroke.angle()), sin = Math.sin(stroke.angle());
        int steps = stroke.kind() == Kind.GROOVE ? GROOVE_STEPS : PRESS_STEPS;
        double far = 2 * boundingRadius(figure);
        for (int i = 0; i < steps; i++) {
            switch (stroke.kind()) {
                case GROOVE -> {
                    double t = (i / (double) (steps - 1) - 0.5) * 5 * radius;
                    input.publishRay(top[0] + t * cos, top[1] + t * sin, above, 0, 0, -1, true);
                }
                case PRESS -> input.publishRay(top[0], top[1], above, 0, 0, -1, true);
                case SIDE -> input.publishRay(top[0] + far * cos, top[1] + far * sin, top[2] / 4, -cos, -sin, 0, true);
            }
            session.step(now);
            now += SculptWorker.STEP_NANOS;
            afterStep.run();
        }
        input.release();
        session.step(now);
        return now + SculptWorker.STEP_NANOS;
    }

    /** The figure's highest vertex: over the thickest part of a figure inflated from a stroke. */
    static double[] thickest(TriangleMesh figure) {
        int best = 0;
        for (int v = 1; v < figure.vertexCount(); v++) {
            if (figure.z(v) > figure.z(best)) {
                best = v;
            }
        }
        return new double[] {figure.x(best), figure.y(best), figure.z(best)};
    }
}
