package org.teddyx.geometry.joining;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;

/** A part drawn on the sketchpad and the same part given in the figure's plane are one figure. */
class NewPartTest {
    @Test
    void aStrokeOnThePadMakesBitForBitThePartItsMirrorMakesInTheFiguresPlane() {
        List<FigureStrokes.Named> strokes = List.of(FigureStrokes.samples().get(0), FigureStrokes.samples().get(2),
                FigureStrokes.blobs(8, 1).get(0));
        for (FigureStrokes.Named s : strokes) {
            TriangleMesh drawn = NewPart.ofSketch(s.stroke(), -1);
            TriangleMesh given = NewPart.of(mirrored(s.stroke()), -1);
            assertArrayEquals(given.positions(), drawn.positions(), s.name());
            assertArrayEquals(given.triangles(), drawn.triangles(), s.name());
        }
    }

    /** The stroke in the figure's plane: y up where the pad's runs down. */
    private static Stroke mirrored(Stroke s) {
        double[] y = s.ys();
        for (int i = 0; i < y.length; i++) {
            y[i] = -y[i];
        }
        return Stroke.of(s.xs(), y, null);
    }
}
