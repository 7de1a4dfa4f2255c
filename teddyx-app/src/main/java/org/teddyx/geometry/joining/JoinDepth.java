package org.teddyx.geometry.joining;

import java.util.Locale;
import java.util.regex.Pattern;

/**
 * Where in depth (z, towards the viewer who sees the figure along its z axis) a new part goes:
 * in front of the figure, behind it, through it, or moved by a given z offset.
 *
 * @param mode which of the four
 * @param offset the z offset for {@link Mode#OFFSET}, else 0
 */
public record JoinDepth(Mode mode, double offset) {
    /** The four placements. */
    public enum Mode {
        /** The part's back surface meets the figure's front (+z) surface, sunk a little into it. */
        FRONT,
        /** The mirror image: the part's front meets the figure's back. */
        BACK,
        /** The part's middle at the figure's middle depth where they overlap. */
        THROUGH,
        /** The part as the pipeline makes it (centred on z = 0), moved by a given z offset. */
        OFFSET;

        public String word() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /** A plain decimal number (no hexadecimal, no NaN or infinity, no type suffix). */
    private static final Pattern NUMBER = Pattern.compile("[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?");

    public static final JoinDepth FRONT = new JoinDepth(Mode.FRONT, 0);
    public static final JoinDepth BACK = new JoinDepth(Mode.BACK, 0);
    public static final JoinDepth THROUGH = new JoinDepth(Mode.THROUGH, 0);

    public JoinDepth {
        if (!Double.isFinite(offset)) {
            throw new IllegalArgumentException("the z offset must be finite, not " + offset);
        }
    }

    /** The part moved by {@code z}. */
    public static JoinDepth offset(double z) {
        return new JoinDepth(Mode.OFFSET, z);
    }

    /** {@code front}, {@code back}, {@code through} or a finite number (a z offset); null for anything else. */
    public static JoinDepth parse(String word) {
        switch (word) {
            case "front" -> {
                return FRONT;
            }
            case "back" -> {
                return BACK;
            }
            case "through" -> {
                return THROUGH;
            }
            default -> {
                double z = NUMBER.matcher(word).matches() ? Double.parseDouble(word) : Double.NaN;
                return Double.isFinite(z) ? offset(z) : null;
            }
        }
    }

    /** How the command line and the file header say it. */
    public String word() {
        return mode == Mode.OFFSET ? String.format(Locale.ROOT, "z %+.6g", offset) : mode.word();
    }
}
