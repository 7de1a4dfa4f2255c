package org.teddyx.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.geometry.stroke.StrokePreparation;

/**
 * How the commands turn a STROKE argument into a valid polygon: read the file (the app's JSON
 * stroke file, or a poly2tri {@code .dat} polygon), filter a JSON stroke's points to the minimum
 * distance (a {@code .dat} polygon is used as given), repair pen artefacts unless told not to,
 * and validate.
 */
final class StrokeInput {
    private StrokeInput() {}

    /**
     * @param minDistance the filter's minimum distance for a JSON stroke; negative: the default
     * @throws InvalidStrokeException naming the file and what is wrong where
     * @throws org.teddyx.io.InputFileException when the file cannot be read as a stroke file at all
     */
    static Stroke load(Path file, boolean repair, double minDistance) throws IOException {
        Stroke raw = StrokeFiles.read(file);
        boolean dat = file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".dat");
        return prepare(raw, dat ? 0 : minDistance, repair, file.getFileName().toString());
    }

    /** Filters, repairs (optionally) and validates; errors start with {@code name}. */
    static Stroke prepare(Stroke raw, double minDistance, boolean repair, String name) {
        try {
            return StrokePreparation.prepare(raw, minDistance, repair);
        } catch (InvalidStrokeException e) {
            throw e.prefixed(name + ": ");
        }
    }

}
