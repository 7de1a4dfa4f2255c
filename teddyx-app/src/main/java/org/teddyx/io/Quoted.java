package org.teddyx.io;

/**
 * How an error message quotes what the user gave (a cell of a file, an option's value): in single
 * quotes, at most {@link InputLimits#QUOTED_CHARACTERS} characters, control characters escaped, so
 * a 10 MB line or a run of NUL bytes is never echoed and the message stays on one line.
 */
public final class Quoted {
    private Quoted() {}

    /** {@code text} quoted, cut short with {@code ...} and its length when it is long. */
    public static String of(CharSequence text) {
        int n = text.length();
        int shown = Math.min(n, InputLimits.QUOTED_CHARACTERS);
        if (shown < n && Character.isHighSurrogate(text.charAt(shown - 1))) {
            shown--; // never split a character in two
        }
        StringBuilder out = new StringBuilder(shown + 32).append('\'');
        for (int i = 0; i < shown; i++) {
            char c = text.charAt(i);
            if (Character.isISOControl(c) || c == '\u2028' || c == '\u2029') {
                out.append(String.format("\\u%04x", (int) c));
            } else {
                out.append(c);
            }
        }
        out.append(shown < n ? "...'" : "'");
        if (shown < n) {
            out.append(" (").append(n).append(" characters)");
        }
        return out.toString();
    }

    /** One character quoted, as {@link #of(CharSequence)} does. */
    public static String of(char c) {
        return of(String.valueOf(c));
    }
}
