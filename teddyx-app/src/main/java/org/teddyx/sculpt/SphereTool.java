package org.teddyx.sculpt;

/**
 * The sculpting tool: a sphere, the haptic cursor itself, that carves or extrudes the surface it
 * touches.
 *
 * @param mode carve (push in) or extrude (pull out)
 * @param radius the sphere's radius in the figure's units; only vertices inside it move
 * @param strength how fast the surface under the tool's centre moves, in tool radii per second
 *        (the falloff slows it towards the rim)
 */
public record SphereTool(ToolMode mode, double radius, double strength) {
    /** A stroke never moves the surface faster than this, in radii per second. */
    public static final double MAX_STRENGTH = 20;

    public SphereTool {
        if (mode == null) {
            throw new IllegalArgumentException("tool mode is required");
        }
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("tool radius must be finite and > 0, got " + radius);
        }
        if (!(strength > 0 && strength <= MAX_STRENGTH)) {
            throw new IllegalArgumentException("tool strength must be in (0, " + MAX_STRENGTH + "] radii per second, got "
                    + strength);
        }
    }

    public SphereTool withMode(ToolMode m) {
        return new SphereTool(m, radius, strength);
    }

    public SphereTool withRadius(double r) {
        return new SphereTool(mode, r, strength);
    }

    public SphereTool withStrength(double s) {
        return new SphereTool(mode, radius, s);
    }

    /** How far the surface under the centre moves in {@code seconds}. */
    public double depthFor(double seconds) {
        return strength * radius * seconds;
    }
}
