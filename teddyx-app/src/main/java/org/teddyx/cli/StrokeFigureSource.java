package org.teddyx.cli;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/**
 * Stroke files (the app's JSON or poly2tri's .dat) through the 2D pipeline exactly as
 * {@code triangulate} takes them (filtered, repaired, validated, errors naming the file), then the
 * CDT of the method asked for (the exact one, or the thesis's approximate one), pruned and fanned.
 */
final class StrokeFigureSource implements FlatFigureSource {
    @Override
    public PlanarFigure read(Path file, TriangulationMethod method) throws IOException {
        return TeddyPipeline.flat(StrokeInput.load(file, true, -1), method);
    }
}
