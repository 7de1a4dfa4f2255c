package org.teddyx.cli;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/** Stroke files (the app's JSON or poly2tri's .dat) through the 2D pipeline, repaired, exact CDT. */
final class StrokeFigureSource implements FlatFigureSource {
    @Override
    public PlanarFigure read(Path file) throws IOException {
        return FlatFigures.of(StrokeFiles.read(file), TriangulationMethod.EXACT, true);
    }
}
