package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.geometry.pipeline.Figure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.io.InputLimits;
import org.teddyx.testing.MeshChecker;

/**
 * A million-point outline (a traced scan) becomes a figure: the default filter thins it to a few
 * hundred points first. What the filter leaves above the figure limit, and input above the stroke
 * limit, is refused in one line before the work that would need the memory.
 */
class LargeStrokeTest {
    private static Stroke outline(int n) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n, r = 1 + 0.25 * Math.sin(3 * t) + 0.1 * Math.cos(5 * t);
            x[i] = 400 + 200 * r * Math.cos(t);
            y[i] = 300 + 200 * r * Math.sin(t);
        }
        return Stroke.of(x, y, null);
    }

    @Test
    void aMillionPointOutlineIsThinnedByTheDefaultFilterAndInflated() {
        Figure f = TeddyPipeline.build(outline(InputLimits.MAX_STROKE_POINTS), -1, true, FigureOptions.DEFAULT);
        assertTrue(f.polygon().size() < 1000, f.polygon().size() + " points after the filter");
        MeshChecker.assertWellFormed(f.mesh(), "the million-point outline's figure");
    }

    @Test
    void aMillionPointOutlineKeptWhole_isRefusedInOneLineBeforeTheTriangulation() {
        InvalidStrokeException e = assertThrows(InvalidStrokeException.class,
                () -> StrokePreparation.prepare(outline(InputLimits.MAX_STROKE_POINTS), 0, true));
        assertEquals("invalid stroke: 1000000 of its 1000000 points remain after the filter, more than the 100000 a figure is made"
                + " from (a larger minimum distance, or the default, thins it)", e.getMessage());
    }

    @Test
    void moreThanAMillionPoints_areRefusedBeforeTheFilter() {
        InvalidStrokeException e = assertThrows(InvalidStrokeException.class,
                () -> StrokePreparation.prepare(outline(InputLimits.MAX_STROKE_POINTS + 1), -1, true));
        assertEquals("invalid stroke: it has 1000001 points, more than the 1000000 a stroke may have", e.getMessage());
    }
}
