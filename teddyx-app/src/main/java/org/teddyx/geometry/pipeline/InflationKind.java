package org.teddyx.geometry.pipeline;

import java.util.Locale;
import org.teddyx.io.Quoted;

/** How the flat figure is raised into 3D. */
public enum InflationKind {
    /**
     * The thesis's inflation (Section II and III): the pruned chordal axis raised by its elevation,
     * quarter-ellipse arcs of its roundness down to the stroke, the axis smoothed with B-splines.
     */
    CHORDAL,
    /**
     * The stroke's inside meshed evenly and raised to the square root of the Poisson equation's
     * solution (-Lap f = 4, f = 0 on the stroke) times the elevation, mirrored below: a circle gives
     * a sphere (org.teddyx.geometry.poisson). Roundness and smoothing do not apply.
     */
    POISSON;

    /** The name the command line and the OBJ header use. */
    public String word() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The inflation named {@code word} ({@code chordal} or {@code poisson}). */
    public static InflationKind of(String word) {
        for (InflationKind k : values()) {
            if (k.word().equals(word)) {
                return k;
            }
        }
        throw new IllegalArgumentException("unknown inflation " + Quoted.of(word) + " (chordal or poisson)");
    }
}
