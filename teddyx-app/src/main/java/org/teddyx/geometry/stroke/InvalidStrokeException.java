package org.teddyx.geometry.stroke;

import java.util.Optional;
import org.teddyx.geometry.Point2;

/**
 * The thesis's "invalid stroke": the drawn loop does not bound a simple polygon, or a stroke file
 * cannot be read. The message is one line saying what is wrong and where (point or segment
 * indices, coordinates and, when the stroke came from a file, its line numbers); {@link #where()}
 * is the point a drawing program can mark, when there is one (where the stroke crosses itself).
 */
public final class InvalidStrokeException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final transient Point2 where;

    public InvalidStrokeException(String message) {
        this(message, null);
    }

    public InvalidStrokeException(String message, Point2 where) {
        super(message);
        this.where = where;
    }

    /** The same problem with {@code prefix} (e.g. the file name) in front of the message. */
    public InvalidStrokeException prefixed(String prefix) {
        return new InvalidStrokeException(prefix + getMessage(), where);
    }

    /** The point in the stroke's coordinates the problem is at, if it has one. */
    public Optional<Point2> where() {
        return Optional.ofNullable(where);
    }
}
