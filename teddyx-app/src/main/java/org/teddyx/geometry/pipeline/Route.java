package org.teddyx.geometry.pipeline;

import java.util.Locale;
import org.teddyx.io.Quoted;

/** What happens to the figure after the inflation and the B-spline smoothing. */
public enum Route {
    /**
     * The thesis's route exactly: the inflated, B-spline smoothed mesh is the figure (then the
     * quadric refinement, when asked). REPRODUCING.md and the thesis's illustrations use it.
     */
    FAITHFUL,
    /**
     * The thesis's route, then isotropic remeshing onto the inflated surface and volume-keeping
     * fairing (docs/inflation.md): well-shaped triangles of even size, no ribs. The default.
     */
    BEAUTIFIED;

    /** The name the command line and the OBJ header use. */
    public String word() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The route named {@code word} ({@code faithful} or {@code beautified}). */
    public static Route of(String word) {
        for (Route r : values()) {
            if (r.word().equals(word)) {
                return r;
            }
        }
        throw new IllegalArgumentException("unknown route " + Quoted.of(word) + " (faithful or beautified)");
    }
}
