package org.teddyx.sculpt;

/**
 * What the sphere tool does to the clay it touches (the thesis's abstract: "carving and
 * extruding details from it ... much as a sculptor does with stone or clay").
 */
public enum ToolMode {
    /** Push in: the surface under the tool gives way, the figure loses volume. */
    CARVE(-1),
    /** Pull out: the surface under the tool rises, the figure gains volume. */
    EXTRUDE(+1);

    private final int sign;

    ToolMode(int sign) {
        this.sign = sign;
    }

    /** -1 for carving (against the surface's normal), +1 for extruding (along it). */
    public int sign() {
        return sign;
    }
}
