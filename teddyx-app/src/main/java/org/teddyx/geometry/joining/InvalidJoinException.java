package org.teddyx.geometry.joining;

/**
 * A join that cannot be made: the new part does not overlap the figure (seen along z, or in depth
 * at the offset asked for), or a part is not a closed manifold. The message is one line saying what
 * is wrong, for the command line and the window's status.
 */
public final class InvalidJoinException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InvalidJoinException(String message) {
        super(message);
    }
}
