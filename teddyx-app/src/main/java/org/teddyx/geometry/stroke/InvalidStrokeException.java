package org.teddyx.geometry.stroke;

/**
 * The thesis's "invalid stroke": the drawn loop does not bound a simple polygon, or a stroke file
 * cannot be read. The message is one line saying what is wrong and where (point or segment
 * indices, coordinates and, when the stroke came from a file, its line numbers).
 */
public final class InvalidStrokeException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InvalidStrokeException(String message) {
        super(message);
    }
}
