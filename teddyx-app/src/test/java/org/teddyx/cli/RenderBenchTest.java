package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.Displays;

class RenderBenchTest {
    @Test
    void theBenchTorusIsClosedAndHasAtLeastTheAskedTriangles() {
        for (int asked : new int[] {10, 10_000, 123_457}) {
            TriangleMesh t = RenderBench.torus(asked);
            assertTrue(t.triangleCount() >= asked && t.triangleCount() < asked * 1.05 + 20, asked + " -> " + t.triangleCount());
            Map<Long, Integer> edges = new HashMap<>();
            for (int f = 0; f < t.triangleCount(); f++) {
                for (int c = 0; c < 3; c++) {
                    long u = t.corner(f, c), v = t.corner(f, (c + 1) % 3);
                    edges.merge(u << 32 | v, 1, Integer::sum);
                }
            }
            for (long e : edges.keySet()) {
                assertEquals(1, edges.get(e));
                assertEquals(1, edges.getOrDefault((e & 0xffffffffL) << 32 | e >>> 32, 0), "every edge has its twin");
            }
            assertEquals(0, t.vertexCount() - edges.size() / 2 + t.triangleCount(), "a torus has Euler characteristic 0");
        }
    }

    @Test
    void theRenderBenchPrintsBothUploadPathsAndTheirRatio() {
        Displays.require();
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        ByteArrayOutputStream errBytes = new ByteArrayOutputStream();
        int status = Main.run(new String[] {"bench", "render", "--triangles", "2000", "--seconds", "0.2", "--size", "64x48"},
                new PrintStream(bytes, true, StandardCharsets.UTF_8), new PrintStream(errBytes, true, StandardCharsets.UTF_8));
        String out = bytes.toString(StandardCharsets.UTF_8);
        assertEquals(0, status, errBytes.toString(StandardCharsets.UTF_8));
        List<String> rows = out.lines().filter(l -> l.trim().matches("\\d+ +[\\d.]+ +[\\d.]+ +[\\d.]+")).toList();
        assertEquals(1, rows.size(), out);
        assertTrue(rows.get(0).trim().startsWith("2"), out);
    }

    @Test
    void badOptionsAreUsageErrors() {
        ByteArrayOutputStream errBytes = new ByteArrayOutputStream();
        int status = Main.run(new String[] {"bench", "render", "--triangles", "many"}, new PrintStream(new ByteArrayOutputStream()),
                new PrintStream(errBytes, true, StandardCharsets.UTF_8));
        assertEquals(2, status);
        assertTrue(errBytes.toString(StandardCharsets.UTF_8).contains("bad value 'many' for --triangles"));
    }
}
