package org.teddyx.geometry.joining;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.TestFigures;

class ColumnCrossingsTest {
    @Test
    void columnsThroughTheBoxsEdgesAndCornersCrossItTwiceInsideAndNeverOutside() {
        // A 4-by-4 box: columns at multiples of 0.25 run exactly through its triangles' edges and
        // corners, on its top and bottom and along its side walls, where a naive test counts twice or not at all.
        TriangleMesh box = TestFigures.box(4);
        ColumnCrossings columns = ColumnCrossings.of(box);
        for (int i = -6; i <= 6; i++) {
            for (int j = -6; j <= 6; j++) {
                double x = 0.25 * i, y = 0.25 * j;
                double[] z = columns.at(x, y);
                // The step (+x, then +y) moves a column on the walls x = -1 or y = -1 inside, on x = 1 or y = 1 outside.
                boolean inside = x >= -1 && x < 1 && y >= -1 && y < 1;
                assertEquals(inside ? 2 : 0, z.length, "the column at " + x + " " + y);
                if (inside) {
                    assertEquals(-1, z[0], 1e-12);
                    assertEquals(1, z[1], 1e-12);
                }
            }
        }
    }
}
