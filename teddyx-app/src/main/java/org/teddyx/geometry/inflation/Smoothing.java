package org.teddyx.geometry.inflation;

import org.teddyx.io.Quoted;

/** Whether the raised chordal axis is smoothed before the mesh is built. */
public enum Smoothing {
    /** The chordal points stay where the elevation put them: the thesis's "humps" show. */
    NONE("none"),
    /** The thesis's cure: the chordal points are fitted to uniform cubic B-splines, curve by curve. */
    BSPLINE("bspline");

    private final String word;

    Smoothing(String word) {
        this.word = word;
    }

    /** The word the command line uses. */
    public String word() {
        return word;
    }

    /** The word, as menus and the command line show it. */
    @Override
    public String toString() {
        return word;
    }

    /** The smoothing named {@code word} ({@code none} or {@code bspline}). */
    public static Smoothing of(String word) {
        for (Smoothing s : values()) {
            if (s.word.equals(word)) {
                return s;
            }
        }
        throw new IllegalArgumentException("unknown smoothing " + Quoted.of(word) + " (none or bspline)");
    }
}
