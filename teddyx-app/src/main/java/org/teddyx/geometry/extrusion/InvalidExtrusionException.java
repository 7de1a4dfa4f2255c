package org.teddyx.geometry.extrusion;

/**
 * An extrusion that cannot be made: the base loop misses the figure, crosses its outline or
 * itself, or the silhouette does not start and end at the base, crosses itself or bends too
 * sharply to sweep the base along. The message is one line saying what is wrong and where.
 */
public final class InvalidExtrusionException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InvalidExtrusionException(String message) {
        super(message);
    }
}
