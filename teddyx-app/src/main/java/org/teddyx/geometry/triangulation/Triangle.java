package org.teddyx.geometry.triangulation;

/** A triangle of a {@link Triangulation}: three point indices, counter-clockwise (positive orient2d). */
public record Triangle(int a, int b, int c) {
    /** Corner i (0, 1 or 2). */
    public int corner(int i) {
        return switch (i) {
            case 0 -> a;
            case 1 -> b;
            case 2 -> c;
            default -> throw new IndexOutOfBoundsException("corner " + i);
        };
    }
}
