package org.teddyx.samples;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;

/**
 * The built-in sample strokes, stroke files under {@code org/teddyx/samples/}: the thesis's
 * 10-point shape (Illustration 1), a teddy-bear outline, a bean (Illustration 24) and a long
 * sausage, the elongated shape where the thesis's humps show (Illustration 20).
 */
public final class Samples {
    private static final List<String> NAMES = List.of("ten-point", "teddy", "bean", "elongated");

    private Samples() {}

    /** The samples' names, in the order pictures show them. */
    public static List<String> names() {
        return NAMES;
    }

    /**
     * The sample stroke called {@code name}.
     *
     * @throws IllegalArgumentException when there is no such sample
     */
    public static Stroke stroke(String name) {
        if (!NAMES.contains(name)) {
            throw new IllegalArgumentException("no sample stroke '" + name + "' (samples: " + String.join(", ", NAMES) + ")");
        }
        try (InputStream in = Samples.class.getResourceAsStream(name + ".json")) {
            if (in == null) {
                throw new IllegalStateException("sample resource " + name + ".json is missing from the jar");
            }
            return StrokeFiles.parseJson(new String(in.readAllBytes(), StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
