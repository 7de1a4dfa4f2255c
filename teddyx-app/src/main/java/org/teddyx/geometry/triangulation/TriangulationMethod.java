package org.teddyx.geometry.triangulation;

import java.util.Locale;
import org.teddyx.io.Quoted;

/** How {@link Triangulator} triangulates a stroke. */
public enum TriangulationMethod {
    /** The thesis's approximate CDT: convex split, then divide-and-conquer Delaunay in each piece, joined. */
    THESIS,
    /**
     * The exact CDT: what Lawson flips make of the thesis's approximate CDT, computed by
     * Delaunay triangulation of all the points and recovery of the polygon's edges.
     */
    EXACT;

    /** The method named on the command line ({@code thesis} or {@code exact}). */
    public static TriangulationMethod parse(String name) {
        for (TriangulationMethod m : values()) {
            if (m.name().toLowerCase(Locale.ROOT).equals(name)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown triangulation method " + Quoted.of(name) + " (thesis or exact)");
    }

    /** The name used on the command line. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The name, as the window's menus and the command line show it. */
    @Override
    public String toString() {
        return cliName();
    }
}
