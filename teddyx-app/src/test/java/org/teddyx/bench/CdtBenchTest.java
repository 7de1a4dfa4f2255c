package org.teddyx.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * bench cdt runs end to end on small sizes and prints one line per family and size, with the bytes a run allocates and
 * every peer it has.
 */
class CdtBenchTest {
    @Test
    void theBenchPrintsOursBesideJtsAndTriangleOrSaysWhyTriangleIsSkipped() throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        CdtBench.run(new String[] {"--sizes", "300,600", "--runs", "2", "--warm-ups", "1", "--jit-rounds", "1", "--jts-max", "300"},
                new PrintStream(bytes, true, StandardCharsets.UTF_8));
        String[] lines = bytes.toString(StandardCharsets.UTF_8).strip().split("\n");
        assertEquals(5, lines.length, String.join("\n", lines));
        assertTrue(lines[1].startsWith("blob 300 points (298 triangles): teddyx median "), lines[1]);
        assertTrue(lines[1].contains(" MB allocated per run | JTS median ") && lines[1].contains("ratio"), lines[1]);
        assertTrue(lines[2].contains("| JTS skipped above --jts-max 300"), lines[2]);
        assertTrue(lines[3].startsWith("near-circle 300 points (298 triangles)"), lines[3]);
        for (int i = 1; i < lines.length; i++) {
            assertTrue(lines[i].contains("| Triangle median ") || lines[i].contains("| Triangle skipped: "), lines[i]);
        }
    }

    @Test
    void bothFamiliesAreSimplePolygonsAtEverySize() {
        for (String family : new String[] {"blob", "near-circle"}) {
            for (int n : new int[] {1000, 100_000}) {
                double[][] xy = CdtBench.polygon(family, n, new Random(n));
                StrokeValidator.validate(Stroke.of(xy[0], xy[1], null));
            }
        }
    }
}
