package org.teddyx.geometry.stroke;

/** The direction a stroke runs around its interior, as the user sees it on the y-down sketchpad. */
public enum ScreenOrientation {
    /** Clockwise on screen: the thesis's determinants are positive. */
    CLOCKWISE(1),
    /** Counter-clockwise on screen: the thesis's determinants are negative. */
    COUNTER_CLOCKWISE(-1);

    private final int determinantSign;

    ScreenOrientation(int determinantSign) {
        this.determinantSign = determinantSign;
    }

    /**
     * The sign of {@code orient2d(p[k-1], p[k], p[k+1])} at a convex point of a stroke running
     * this way; a point whose determinant has the other sign is a concave (reflex) point.
     */
    public int determinantSign() {
        return determinantSign;
    }
}
