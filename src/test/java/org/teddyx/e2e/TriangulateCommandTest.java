package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code teddyx triangulate} and {@code teddyx figures} run as a user runs them, from the jar. */
class TriangulateCommandTest {
    @TempDir
    Path tmp;

    private static Path appJar() {
        return Path.of(System.getProperty("teddyx.appJar"));
    }

    private static Path stroke(String name) {
        return Path.of(System.getProperty("teddyx.root"), "teddyx-app", "src", "test", "resources", "strokes", name);
    }

    private ChildJvm.Result teddyx(String... args) throws Exception {
        List<String> cmd = new java.util.ArrayList<>(List.of("-Djava.awt.headless=true", "-jar", appJar().toString()));
        cmd.addAll(List.of(args));
        return ChildJvm.run(cmd, Map.of(), 120);
    }

    /** Reads back the OBJ: every face names existing vertices, z is 0, and the face count is as reported. */
    private static int[] readObj(Path obj) throws Exception {
        int v = 0, f = 0;
        for (String line : Files.readAllLines(obj)) {
            String[] w = line.trim().split("\\s+");
            if (w[0].equals("v")) {
                assertEquals(4, w.length, line);
                assertEquals(0.0, Double.parseDouble(w[3]), line);
                v++;
            } else if (w[0].equals("f")) {
                assertEquals(4, w.length, line);
                for (int i = 1; i < 4; i++) {
                    int k = Integer.parseInt(w[i]);
                    assertTrue(k >= 1 && k <= v, line);
                }
                f++;
            }
        }
        return new int[] {v, f};
    }

    @Test
    void aPenStrokeBecomesAnObjOfItsCdtAndOfItsPrunedTriangulation() throws Exception {
        Path cdt = tmp.resolve("cdt.obj"), pruned = tmp.resolve("pruned.obj");
        ChildJvm.Result r = teddyx("triangulate", stroke("overshoot.json").toString(), "-o", cdt.toString());
        assertEquals(0, r.status(), r.err());
        int[] counts = readObj(cdt);
        assertEquals(counts[0] - 2, counts[1], "a polygon of n points has n - 2 triangles");
        r = teddyx("triangulate", stroke("blob.json").toString(), "--method", "thesis", "--stage", "pruned", "-o", pruned.toString());
        assertEquals(0, r.status(), r.err());
        counts = readObj(pruned);
        assertTrue(counts[0] > 100 && counts[1] > 98, java.util.Arrays.toString(counts));
    }

    @Test
    void anInvalidStrokeExitsWithStatusTwoAndOneLineSayingWhere() throws Exception {
        Path out = tmp.resolve("eight.obj");
        ChildJvm.Result r = teddyx("triangulate", stroke("figure-eight.json").toString(), "-o", out.toString());
        assertEquals(2, r.status());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains("figure-eight.json") && r.err().contains("crosses itself") && r.err().contains("segment"), r.err());
        assertFalse(Files.exists(out));
        r = teddyx("triangulate", stroke("overshoot.json").toString(), "--no-repair", "-o", out.toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("at lines"), r.err());
    }

    @Test
    void figuresWritesOnePictureOfEachStageForEverySample() throws Exception {
        ChildJvm.Result r = teddyx("figures", "-o", tmp.toString());
        assertEquals(0, r.status(), r.err());
        for (String sample : List.of("ten-point", "teddy", "bean")) {
            for (String stage : List.of("1-stroke", "2-convex-split", "3-approximate-cdt", "4-cdt", "5-chordal-axis", "6-pruning", "7-final")) {
                Path png = tmp.resolve(sample + "-" + stage + ".png");
                assertTrue(Files.size(png) > 1000, png.toString());
                javax.imageio.ImageIO.read(png.toFile());
            }
        }
    }
}
