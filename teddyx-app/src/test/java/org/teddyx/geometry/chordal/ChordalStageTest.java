package org.teddyx.geometry.chordal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Invariants;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.geometry.stroke.StrokeValidator;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.samples.Samples;

/** Invariants of the chordal axis, the pruning and the final triangulation, on every stroke we have. */
class ChordalStageTest {
    private static List<Stroke> strokes() throws Exception {
        List<Stroke> out = new ArrayList<>();
        for (String name : Samples.names()) {
            out.add(StrokeValidator.validate(Samples.stroke(name)));
        }
        Random rnd = new Random(71);
        for (int k = 0; k < 150; k++) {
            Stroke s = k % 2 == 0 ? TestPolygons.star(rnd, 3 + rnd.nextInt(60), 0.05 + 0.9 * rnd.nextDouble(), 100)
                    : TestPolygons.blob(rnd, 10 + rnd.nextInt(300), 3 * rnd.nextDouble());
            if (StrokeValidator.isValid(s)) {
                out.add(StrokeValidator.validate(s));
            }
        }
        String shared = System.getProperty("teddyx.shared");
        if (shared != null && java.nio.file.Files.isDirectory(Path.of(shared, "corpus", "polygons"))) {
            for (Path p : TestPolygons.corpusPolygons()) {
                try {
                    out.add(StrokeValidator.validate(StrokeFiles.read(p)));
                } catch (InvalidStrokeException e) {
                    // not a single simple loop
                }
            }
        }
        return out;
    }

    @Test
    void theInitialChordalAxisIsATreeWithOneTipPerTerminalTriangle() throws Exception {
        for (Stroke s : strokes()) {
            for (TriangulationMethod m : TriangulationMethod.values()) {
                Triangulation t = Triangulator.triangulateValid(s, m);
                ChordalAxis axis = ChordalAxis.of(t);
                int nodes = axis.points().size();
                assertNull(Invariants.isTree(nodes, IntStream.range(0, nodes).boxed().toList(), axis.edges()), s.points().toString());
                int[] degree = new int[nodes];
                axis.edges().forEach(e -> {
                    degree[e.from()]++;
                    degree[e.to()]++;
                });
                for (int j : axis.junctions()) {
                    assertEquals(3, degree[j]);
                }
                long leaves = IntStream.range(0, nodes).filter(v -> degree[v] <= 1).count();
                assertEquals(axis.terminals().size(), leaves);
            }
        }
    }

    @Test
    void thePrunedTriangulationCoversThePolygonAndItsAxisIsATreeOfTriangleEdges() throws Exception {
        for (Stroke s : strokes()) {
            for (TriangulationMethod m : TriangulationMethod.values()) {
                ChordalTriangulation f = Pruning.of(Triangulator.triangulateValid(s, m)).triangulation();
                String where = m + " " + s.points();
                assertEquals(s.size(), f.boundaryCount());
                assertNull(Invariants.coversPolygonExactly(f.points(), f.boundaryCount(), f.triangles()), where);
                assertNull(Invariants.isTree(f.chordalCount(),
                        IntStream.range(f.boundaryCount(), f.points().size()).boxed().toList(), f.axis()), where);
                Set<Long> edges = new HashSet<>();
                for (Triangle t : f.triangles()) {
                    int chordal = 0;
                    for (int i = 0; i < 3; i++) {
                        edges.add(key(t.corner(i), t.corner((i + 1) % 3)));
                        chordal += f.isChordal(t.corner(i)) ? 1 : 0;
                    }
                    assertTrue(chordal == 1 || chordal == 2, "triangle " + t + " has " + chordal + " chordal corners, " + where);
                }
                for (AxisEdge e : f.axis()) {
                    assertTrue(edges.contains(key(e.from(), e.to())), "axis edge " + e + " is not a triangle edge, " + where);
                }
                assertTrue(!f.terminals().isEmpty());
            }
        }
    }

    @Test
    void theTeddySampleHasOneFanPerLimb() {
        Pruning.Result r = Pruning.of(Triangulator.triangulate(Samples.stroke("teddy"), TriangulationMethod.EXACT));
        // Head, two ears, two arms, two legs: seven terminal polygons. The head's fan is
        // centred on a junction (case b), so the pruned axis ends in the other six.
        assertEquals(7, r.fans().size());
        assertEquals(1, r.fans().stream().filter(Pruning.Fan::atJunction).count());
        assertEquals(6, r.triangulation().terminals().size());
    }

    private static long key(int a, int b) {
        return ((long) Math.min(a, b) << 32) | Math.max(a, b);
    }
}
