package org.teddyx.ui;

import java.io.IOException;
import java.nio.file.Path;

/** File > Save Stroke and Open Stroke: how a stroke is kept on disk. */
public interface StrokeFiles {
    /** The file name extension, without the dot, that the file dialogs offer. */
    String extension();

    /** Writes {@code stroke} to {@code file}, atomically. */
    void save(SketchedStroke stroke, Path file) throws IOException;

    /** Reads the stroke in {@code file}; a malformed file is an error naming the line and what is wrong. */
    SketchedStroke open(Path file) throws IOException;
}
