package org.teddyx.cli;

import java.io.IOException;
import java.nio.file.Path;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/**
 * Where the 3D commands get their flat figure from: a stroke file taken through the 2D pipeline
 * (read, repaired, validated, triangulated, axis pruned and fanned).
 */
interface FlatFigureSource {
    /**
     * The final flat figure of the stroke in {@code file}, made from the CDT {@code method} computes.
     *
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException when the stroke is invalid, one line
     *         saying what is wrong and where
     */
    PlanarFigure read(Path file, TriangulationMethod method) throws IOException;
}
