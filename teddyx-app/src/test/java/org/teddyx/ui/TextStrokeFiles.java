package org.teddyx.ui;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.teddyx.io.AtomicFile;

/** Stroke files for UI tests: one "x y" line per point. The product's format belongs to the stroke package. */
final class TextStrokeFiles implements StrokeFiles {
    @Override
    public String extension() {
        return "stroke";
    }

    @Override
    public void save(SketchedStroke stroke, Path file) throws IOException {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < stroke.pointCount(); i++) {
            sb.append(stroke.x(i)).append(' ').append(stroke.y(i)).append('\n');
        }
        AtomicFile.write(file, out -> out.write(sb.toString().getBytes(StandardCharsets.UTF_8)));
    }

    @Override
    public SketchedStroke open(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file);
        double[] xy = new double[2 * lines.size()];
        for (int i = 0; i < lines.size(); i++) {
            String[] t = lines.get(i).trim().split("\\s+");
            try {
                xy[2 * i] = Double.parseDouble(t[0]);
                xy[2 * i + 1] = Double.parseDouble(t[1]);
            } catch (RuntimeException e) {
                throw new IOException(file + ":" + (i + 1) + ": expected 'x y', got '" + lines.get(i) + "'");
            }
        }
        return new SketchedStroke(xy);
    }
}
