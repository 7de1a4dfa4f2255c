package org.teddyx.ui;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;

/**
 * File > Save Stroke and Open Stroke with the app's JSON stroke file (the format the command
 * line reads too); Open also takes a poly2tri {@code .dat} polygon.
 */
public final class JsonStrokeFiles implements org.teddyx.ui.StrokeFiles {
    @Override
    public String extension() {
        return "json";
    }

    @Override
    public void save(SketchedStroke stroke, Path file) throws IOException {
        StrokeFiles.write(file, stroke.stroke());
    }

    @Override
    public SketchedStroke open(Path file) throws IOException {
        Stroke s;
        try {
            s = StrokeFiles.read(file);
        } catch (InvalidStrokeException e) {
            throw new IOException(e.getMessage(), e); // already names the file and line
        }
        try {
            // The file's lines stay behind: the window names a point by its place on the pad.
            return SketchedStroke.of(Stroke.of(s.xs(), s.ys(), null));
        } catch (IllegalArgumentException e) {
            throw new IOException(file.getFileName() + ": " + e.getMessage(), e);
        }
    }
}
