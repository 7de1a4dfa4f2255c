package org.teddyx.ui;

/**
 * The pipeline refused a stroke (it crosses itself, it encloses no area...). The message says why
 * in words a user reads under "invalid stroke"; {@link #where()} is the pad point to mark, if any.
 */
public final class InvalidStrokeException extends Exception {
    private static final long serialVersionUID = 1L;

    private final double[] where;

    public InvalidStrokeException(String reason, double[] where) {
        super(reason);
        this.where = where == null ? null : where.clone();
    }

    public InvalidStrokeException(String reason) {
        this(reason, null);
    }

    /** The x, y of the pad point the reason is about (a crossing), or {@code null}. */
    public double[] where() {
        return where == null ? null : where.clone();
    }
}
