package org.teddyx.geometry.stroke;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.teddyx.io.AtomicFile;
import org.teddyx.io.InputLimits;
import org.teddyx.io.Quoted;
import org.teddyx.io.TextLines;

/**
 * Reads and writes strokes: the app's own JSON stroke file ({@code .json}, see {@link StrokeJson})
 * and poly2tri's {@code .dat} polygon files (one {@code x y} pair per line; reading stops at the
 * first blank line, as poly2tri's does). Errors name the file and line. Files are written to a
 * temporary file beside the target and then renamed over it, so a reader never sees half a file.
 */
public final class StrokeFiles {
    private StrokeFiles() {}

    /**
     * Reads a stroke, choosing the format by the file name ({@code .dat} is poly2tri's, anything
     * else the JSON stroke file).
     *
     * @throws InvalidStrokeException when the file is malformed, naming the file and line
     * @throws org.teddyx.io.InputFileException when it is missing, unreadable, too large or not UTF-8 text
     */
    public static Stroke read(Path file) throws IOException {
        String text = TextLines.read(file, InputLimits.STROKE_FILE);
        String name = file.getFileName().toString();
        try {
            return isDat(file) ? parseDat(text) : StrokeJson.parse(text);
        } catch (InvalidStrokeException e) {
            throw new InvalidStrokeException(name + ": " + e.getMessage());
        }
    }

    /** Writes the stroke in the format the file name asks for ({@code .dat} or JSON), atomically. */
    public static void write(Path file, Stroke stroke) throws IOException {
        writeAtomically(file, isDat(file) ? formatDat(stroke) : StrokeJson.format(stroke));
    }

    private static boolean isDat(Path file) {
        return file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".dat");
    }

    /** Parses the app's JSON stroke file text ({@link StrokeJson}). */
    public static Stroke parseJson(String text) {
        return StrokeJson.parse(text);
    }

    /** The app's JSON stroke file text for a stroke. */
    public static String formatJson(Stroke stroke) {
        return StrokeJson.format(stroke);
    }

    /** Parses poly2tri's .dat text: the outer ring only; holes and Steiner points are refused. */
    public static Stroke parseDat(String text) {
        List<double[]> points = new ArrayList<>();
        List<Integer> lines = new ArrayList<>();
        String[] rows = text.split("\r\n|\r|\n", -1);
        for (int i = 0; i < rows.length; i++) {
            int line = i + 1;
            String row = rows[i].strip();
            if (row.isEmpty()) {
                break;
            }
            if (row.equalsIgnoreCase("HOLE") || row.equalsIgnoreCase("STEINER")) {
                throw new InvalidStrokeException("line " + line + ": " + row.toUpperCase(Locale.ROOT)
                        + " rings are not supported (a stroke is a single outer loop)");
            }
            String[] cells = row.split("\\s+");
            if (cells.length != 2) {
                throw new InvalidStrokeException("line " + line + ": expected 'x y', got " + Quoted.of(row));
            }
            if (points.size() == InputLimits.MAX_STROKE_POINTS) {
                throw tooManyPoints(line);
            }
            points.add(new double[] {number(cells[0], line), number(cells[1], line)});
            lines.add(line);
        }
        double[] xs = new double[points.size()], ys = new double[points.size()];
        int[] ls = new int[points.size()];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = points.get(i)[0];
            ys[i] = points.get(i)[1];
            ls[i] = lines.get(i);
        }
        return Stroke.of(xs, ys, ls);
    }

    static double number(String cell, int line) {
        try {
            return Double.parseDouble(cell);
        } catch (NumberFormatException e) {
            throw new InvalidStrokeException("line " + line + ": " + Quoted.of(cell) + " is not a number");
        }
    }

    /** The error for a stroke whose point at {@code line} is one more than a stroke may have. */
    static InvalidStrokeException tooManyPoints(int line) {
        return new InvalidStrokeException("line " + line + ": more than " + InputLimits.MAX_STROKE_POINTS
                + " points, the most a stroke may have");
    }

    static String formatDat(Stroke s) {
        StringBuilder out = new StringBuilder();
        for (int i = 0; i < s.size(); i++) {
            out.append(s.x(i)).append(' ').append(s.y(i)).append('\n');
        }
        return out.toString();
    }

    /** Writes text to a temporary file beside {@code file}, then renames it over {@code file}. */
    public static void writeAtomically(Path file, String text) throws IOException {
        AtomicFile.write(file, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }
}
