package org.teddyx.geometry.stroke;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.io.InputLimits;
import org.teddyx.io.Quoted;

/**
 * The app's stroke file: JSON, as the sketchpad saves a stroke.
 *
 * <pre>
 * {
 *   "format": "teddyx-stroke",
 *   "version": 1,
 *   "points": [[x0, y0], [x1, y1], ...]
 * }
 * </pre>
 *
 * Coordinates are sketchpad pixels (y downward), in drawing order; the loop closes from the last
 * point to the first. Other members are ignored. The reader is a small strict JSON parser that
 * knows the line of every value (lines end at LF, CR LF or CR), so an error says where it is; it
 * refuses nesting deeper than {@link InputLimits#MAX_JSON_DEPTH} and strokes of more than
 * {@link InputLimits#MAX_STROKE_POINTS} points.
 */
final class StrokeJson {
    static final String FORMAT = "teddyx-stroke";
    private static final String HEX = "0123456789abcdef";

    private final String text;
    private int pos;
    private int line = 1;

    private StrokeJson(String text) {
        this.text = text;
    }

    static String format(Stroke s) {
        StringBuilder out = new StringBuilder();
        out.append("{\n  \"format\": \"").append(FORMAT).append("\",\n  \"version\": 1,\n  \"points\": [");
        for (int i = 0; i < s.size(); i++) {
            out.append(i == 0 ? "\n    [" : ",\n    [").append(s.x(i)).append(", ").append(s.y(i)).append(']');
        }
        out.append(s.size() == 0 ? "]\n}\n" : "\n  ]\n}\n");
        return out.toString();
    }

    static Stroke parse(String text) {
        return new StrokeJson(text).document();
    }

    private Stroke document() {
        skipSpace();
        expect('{');
        String format = null;
        int formatLine = 1;
        Stroke stroke = null;
        boolean first = true;
        while (true) {
            skipSpace();
            if (peek() == '}' && first) {
                pos++;
                break;
            }
            String key = string();
            skipSpace();
            expect(':');
            skipSpace();
            switch (key) {
                case "format" -> {
                    formatLine = line;
                    format = string();
                }
                case "points" -> stroke = points();
                default -> skipValue(2); // the stroke object is level 1
            }
            skipSpace();
            first = false;
            if (peek() == ',') {
                pos++;
                continue;
            }
            expect('}');
            break;
        }
        skipSpace();
        if (pos < text.length()) {
            throw error("unexpected text after the stroke object");
        }
        if (format != null && !format.equals(FORMAT)) {
            throw new InvalidStrokeException("line " + formatLine + ": format is " + Quoted.of(format) + ", expected '"
                    + FORMAT + "'");
        }
        if (stroke == null) {
            throw new InvalidStrokeException("line " + line + ": the stroke file has no \"points\" array");
        }
        return stroke;
    }

    private Stroke points() {
        expect('[');
        List<double[]> pts = new ArrayList<>();
        List<Integer> lines = new ArrayList<>();
        skipSpace();
        if (peek() == ']') {
            pos++;
        } else {
            while (true) {
                skipSpace();
                int at = line;
                expect('[');
                skipSpace();
                double x = number();
                skipSpace();
                expect(',');
                skipSpace();
                double y = number();
                skipSpace();
                expect(']');
                if (pts.size() == InputLimits.MAX_STROKE_POINTS) {
                    throw StrokeFiles.tooManyPoints(at);
                }
                pts.add(new double[] {x, y});
                lines.add(at);
                skipSpace();
                if (peek() == ',') {
                    pos++;
                    continue;
                }
                expect(']');
                break;
            }
        }
        double[] xs = new double[pts.size()], ys = new double[pts.size()];
        int[] ls = new int[pts.size()];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = pts.get(i)[0];
            ys[i] = pts.get(i)[1];
            ls[i] = lines.get(i);
        }
        return Stroke.of(xs, ys, ls);
    }

    private double number() {
        int start = pos;
        while (pos < text.length() && "+-0123456789.eE".indexOf(text.charAt(pos)) >= 0) {
            pos++;
        }
        String cell = text.substring(start, pos);
        if (cell.isEmpty()) {
            throw error("expected a number");
        }
        if (!cell.matches("-?(0|[1-9][0-9]*)(\\.[0-9]+)?([eE][+-]?[0-9]+)?")) {
            throw error(Quoted.of(cell) + " is not a JSON number");
        }
        return StrokeFiles.number(cell, line);
    }

    private String string() {
        expect('"');
        StringBuilder out = new StringBuilder();
        while (pos < text.length() && text.charAt(pos) != '"') {
            char c = text.charAt(pos++);
            if (c == '\n' || c == '\r') {
                throw error("a string runs past the end of the line");
            }
            if (c == '\\' && pos < text.length()) {
                char e = text.charAt(pos++);
                switch (e) {
                    case 'n' -> out.append('\n');
                    case 't' -> out.append('\t');
                    case 'u' -> out.append(unicodeEscape());
                    default -> out.append(e);
                }
            } else {
                out.append(c);
            }
        }
        expect('"');
        return out.toString();
    }

    /** The four hex digits after {@code \\u}, as the character they name. */
    private char unicodeEscape() {
        int end = Math.min(pos + 4, text.length());
        int code = 0;
        for (int k = pos; k < pos + 4; k++) {
            int digit = k < end ? HEX.indexOf(Character.toLowerCase(text.charAt(k))) : -1;
            if (digit < 0) {
                throw error("bad \\u escape " + Quoted.of("\\u" + text.substring(pos, end))
                        + " (four hex digits expected)");
            }
            code = 16 * code + digit;
        }
        pos += 4;
        return (char) code;
    }

    /** Skips a value that is, if an array or an object, at nesting level {@code depth}; refuses deeper than the limit. */
    private void skipValue(int depth) {
        char c = peek();
        if (c == '"') {
            string();
        } else if (c == '[' || c == '{') {
            char close = c == '[' ? ']' : '}';
            if (depth > InputLimits.MAX_JSON_DEPTH) {
                throw error("arrays and objects nested deeper than " + InputLimits.MAX_JSON_DEPTH);
            }
            pos++;
            skipSpace();
            if (peek() == close) {
                pos++;
                return;
            }
            while (true) {
                skipSpace();
                if (close == '}') {
                    string();
                    skipSpace();
                    expect(':');
                    skipSpace();
                }
                skipValue(depth + 1);
                skipSpace();
                if (peek() == ',') {
                    pos++;
                    continue;
                }
                expect(close);
                return;
            }
        } else if (text.startsWith("true", pos) || text.startsWith("null", pos)) {
            pos += 4;
        } else if (text.startsWith("false", pos)) {
            pos += 5;
        } else {
            number();
        }
    }

    private void skipSpace() {
        while (pos < text.length() && Character.isWhitespace(text.charAt(pos))) {
            char c = text.charAt(pos++);
            if (c == '\n' || c == '\r' && (pos == text.length() || text.charAt(pos) != '\n')) {
                line++; // LF, CR LF and a lone CR each end one line
            }
        }
    }

    private char peek() {
        if (pos >= text.length()) {
            throw error("the file ends too early");
        }
        return text.charAt(pos);
    }

    private void expect(char c) {
        if (peek() != c) {
            throw error("expected '" + c + "' but found " + Quoted.of(text.charAt(pos)));
        }
        pos++;
    }

    private InvalidStrokeException error(String what) {
        return new InvalidStrokeException("line " + line + ": " + what);
    }
}
