package org.teddyx.geometry;

/** A point of the sketchpad plane (x to the right, y downward, as the sketchpad records it). */
public record Point2(double x, double y) {
    @Override
    public String toString() {
        return "(" + x + ", " + y + ")";
    }
}
