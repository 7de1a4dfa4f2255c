package org.teddyx.cli;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.geometry.stroke.Stroke;

/**
 * Where {@code inflate} and {@code humps} get the polygon they hand to
 * {@link org.teddyx.geometry.pipeline.TeddyPipeline}: a stroke file taken as {@code triangulate}
 * takes it ({@link StrokeInput}: filtered, repaired, validated, errors naming the file); their
 * tests give polygons of their own.
 */
interface StrokeSource {
    /** Stroke files, read and prepared. */
    StrokeSource FILES = file -> StrokeInput.load(file, true, -1);

    /**
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException when the stroke is invalid, one line
     *         saying what is wrong and where
     */
    Stroke polygon(Path file) throws IOException;
}
