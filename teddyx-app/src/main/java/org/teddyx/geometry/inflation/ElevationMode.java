package org.teddyx.geometry.inflation;

import org.teddyx.io.Quoted;

/** How far a chordal point is raised (and lowered) from the drawing plane, before the elevation factor. */
public enum ElevationMode {
    /**
     * As the thesis writes it (Section II): the average length of all the edges connected to the
     * chordal point, boundary and chordal neighbours alike. The edges along the axis count too,
     * and how many of them meet a point depends on how the sleeve was cut, which is where the
     * thesis's "humps" come from.
     */
    THESIS("thesis"),
    /**
     * As Igarashi's Teddy does it: the average distance to the boundary points directly connected
     * to the chordal point, an estimate of its distance to the stroke. A sphere from a circle.
     */
    TEDDY("teddy");

    private final String word;

    ElevationMode(String word) {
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

    /** The mode named {@code word} ({@code thesis} or {@code teddy}). */
    public static ElevationMode of(String word) {
        for (ElevationMode m : values()) {
            if (m.word.equals(word)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown elevation mode " + Quoted.of(word) + " (thesis or teddy)");
    }
}
