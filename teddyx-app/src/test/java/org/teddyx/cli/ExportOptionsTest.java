package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.PlyReader;
import org.teddyx.samples.Samples;
import org.teddyx.testing.SpecMeshReaders;
import org.teddyx.testing.TestFigures;

/** {@code --format}, {@code --size} and {@code --obj-colors} on the commands that write a mesh. */
class ExportOptionsTest {
    @TempDir
    Path dir;

    private Path teddy() throws Exception {
        Path stroke = dir.resolve("teddy.json");
        StrokeFiles.write(stroke, Samples.stroke("teddy"));
        return stroke;
    }

    @Test
    void aSketchedFigureIsExportedAsDrawn_theTopOfThePadAtPlusY() throws Exception {
        // A triangle drawn point up on the pad (y grows downward there): apex (100, 0), base at y = 200.
        java.util.List<org.teddyx.geometry.Point2> points = new java.util.ArrayList<>();
        for (int i = 0; i < 40; i++) {
            points.add(new org.teddyx.geometry.Point2(100 - 100 * i / 40.0, 200 * i / 40.0));
        }
        for (int i = 0; i < 40; i++) {
            points.add(new org.teddyx.geometry.Point2(200 * i / 40.0, 200));
        }
        for (int i = 0; i < 40; i++) {
            points.add(new org.teddyx.geometry.Point2(200 - 100 * i / 40.0, 200 - 200 * i / 40.0));
        }
        Path stroke = dir.resolve("apex.json"), obj = dir.resolve("apex.obj");
        StrokeFiles.write(stroke, org.teddyx.geometry.stroke.Stroke.of(points));
        String[] r = CliRun.run("inflate", stroke.toString(), "-o", obj.toString());
        assertEquals("0", r[0], r[2]);
        SpecMeshReaders.Read m = SpecMeshReaders.obj(obj);
        double[] b = SpecMeshReaders.bounds(m);
        double h = b[4] - b[1];
        // The apex is the figure's narrow end: near the top (+y) the figure is narrow, near the bottom wide.
        double topWidth = widthBetween(m, b[4] - 0.1 * h, b[4]), bottomWidth = widthBetween(m, b[1], b[1] + 0.1 * h);
        assertTrue(topWidth < 0.3 * bottomWidth, "narrow at +y (" + topWidth + "), wide at -y (" + bottomWidth + ")");
        assertTrue(SpecMeshReaders.signedVolume(m) > 0, "outward");
    }

    /** The x extent of the vertices with y between {@code lo} and {@code hi}. */
    private static double widthBetween(SpecMeshReaders.Read m, double lo, double hi) {
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        double[] xyz = m.xyz();
        for (int i = 0; i < xyz.length; i += 3) {
            if (xyz[i + 1] >= lo && xyz[i + 1] <= hi) {
                min = Math.min(min, xyz[i]);
                max = Math.max(max, xyz[i]);
            }
        }
        return max - min;
    }

    @Test
    void inflateWritesTheFormatItsOutputNamesCentredAndAtTheAskedSize() throws Exception {
        Path stroke = teddy();
        Path stl = dir.resolve("teddy.stl"), ply = dir.resolve("teddy.out"), obj = dir.resolve("teddy.obj");
        String[] r = CliRun.run("inflate", stroke.toString(), "--size", "80", "-o", stl.toString());
        assertEquals("0", r[0], r[2]);
        SpecMeshReaders.Read s = SpecMeshReaders.stl(stl);
        double[] b = SpecMeshReaders.bounds(s);
        assertEquals(80, Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2])), 1e-3, "80 mm long");
        for (int k = 0; k < 3; k++) {
            assertEquals(0, (b[k] + b[k + 3]) / 2, 1e-3, "centred on axis " + k);
        }
        assertEquals(0, SpecMeshReaders.unmatchedEdges(s), "watertight");
        assertTrue(SpecMeshReaders.signedVolume(s) > 0, "outward");

        r = CliRun.run("inflate", stroke.toString(), "--format", "ply", "-o", ply.toString());
        assertEquals("0", r[0], r[2]);
        SpecMeshReaders.Read p = SpecMeshReaders.ply(ply);
        assertEquals(s.triangles(), p.triangles(), "the same figure in the other format");

        r = CliRun.run("inflate", stroke.toString(), "-o", obj.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(Files.readString(obj).contains("# placement = centred"), "the header says how it was placed");
        double[] ob = SpecMeshReaders.bounds(SpecMeshReaders.obj(obj));
        double[] pb = SpecMeshReaders.bounds(p);
        assertEquals(ob[3] - ob[0], pb[3] - pb[0], 1e-3, "without --size the figure keeps its size");
    }

    @Test
    void refineKeepsAPlyFiguresColoursThroughTheRefinement() throws Exception {
        TriangleMesh sphere = TestFigures.cubeSphere(6);
        int[] rgb = new int[sphere.vertexCount()];
        for (int v = 0; v < rgb.length; v++) {
            rgb[v] = sphere.z(v) > 0 ? 0xc04020 : 0x2040c0;
        }
        Path in = dir.resolve("in.ply"), out = dir.resolve("out.ply");
        MeshExport.forFile(in).write(sphere.withColors(rgb), null, Map.of(), in);
        String[] r = CliRun.run("refine", in.toString(), "--iterations", "3", "-o", out.toString());
        assertEquals("0", r[0], r[2]);
        TriangleMesh refined = PlyReader.read(out);
        assertEquals(sphere.vertexCount(), refined.vertexCount());
        int top = 0, bottom = 0;
        for (int v = 0; v < refined.vertexCount(); v++) {
            // Writing in.ply centred the sphere without turning it; refine takes a file in its own
            // frame and leaves it there: the painted +z half is still at +z.
            if (refined.z(v) > 0.3 && refined.color(v) == 0xc04020) {
                top++;
            }
            if (refined.z(v) < -0.3 && refined.color(v) == 0x2040c0) {
                bottom++;
            }
        }
        assertTrue(top > 0 && bottom > 0, "each half keeps its colour: " + top + ", " + bottom);
    }

    @Test
    void refiningAnExportedFileAgainLeavesItWhereItIs() throws Exception {
        TriangleMesh sphere = TestFigures.ellipsoid(2, 1, 2, 3);
        Path in = dir.resolve("in.stl"), out = dir.resolve("out.stl");
        MeshExport.forFile(in).write(sphere, null, Map.of(), in);
        String[] r = CliRun.run("refine", in.toString(), "--iterations", "0", "-o", out.toString());
        assertEquals("0", r[0], r[2]);
        SpecMeshReaders.Read a = SpecMeshReaders.stl(in), b = SpecMeshReaders.stl(out);
        assertArrayEquals(a.tri(), b.tri());
        assertArrayEquals(a.xyz(), b.xyz(), 1e-5, "centring a centred figure, not turning it: the same corners");
    }

    @Test
    void aCorruptPlyInputIsABadInputInOneLineAndNothingIsWritten() throws Exception {
        Path in = dir.resolve("bad.ply");
        Files.writeString(in, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
        String[] r = CliRun.run("refine", in.toString(), "-o", dir.resolve("o.ply").toString());
        assertEquals("2", r[0]);
        assertEquals(in + ": face 0: vertex index 5 out of range (3 vertices)", r[2].strip().replace("teddyx refine: ", ""));
        assertFalse(Files.exists(dir.resolve("o.ply")));
    }

    @Test
    void badExportOptionsAreUsageErrors() throws Exception {
        Path stroke = teddy();
        String[] r = CliRun.run("inflate", stroke.toString(), "--obj-colors", "-o", dir.resolve("t.ply").toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--obj-colors is for OBJ files"), r[2]);
        r = CliRun.run("inflate", stroke.toString(), "--format", "fbx", "-o", dir.resolve("t.fbx").toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("unknown format \"fbx\" (obj, ply or stl)"), r[2]);
        r = CliRun.run("refine", "x.obj", "--size", "0", "-o", dir.resolve("t.obj").toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--size needs a number from"), r[2]);
        assertEquals(1, r[2].lines().count());
    }

    @Test
    void anObjWithColoursAskedForCarriesThemOnItsVertexLines() throws Exception {
        TriangleMesh sphere = TestFigures.cubeSphere(3);
        int[] rgb = new int[sphere.vertexCount()];
        java.util.Arrays.fill(rgb, 0x336699);
        Path in = dir.resolve("in.ply"), out = dir.resolve("out.obj");
        MeshExport.forFile(in).write(sphere.withColors(rgb), null, Map.of(), in);
        String[] r = CliRun.run("refine", in.toString(), "--iterations", "0", "--obj-colors", "-o", out.toString());
        assertEquals("0", r[0], r[2]);
        int[] back = SpecMeshReaders.obj(out).rgb();
        assertArrayEquals(new int[] {0x33, 0x66, 0x99}, java.util.Arrays.copyOf(back, 3));
    }

    @Test
    void triangulateWritesItsTriangulationInTheStrokesOwnFrameInAnyFormat() throws Exception {
        Path stroke = teddy(), obj = dir.resolve("cdt.obj"), ply = dir.resolve("cdt.ply");
        String[] r = CliRun.run("triangulate", stroke.toString(), "-o", obj.toString());
        assertEquals("0", r[0], r[2]);
        r = CliRun.run("triangulate", stroke.toString(), "--format", "ply", "-o", ply.toString());
        assertEquals("0", r[0], r[2]);
        SpecMeshReaders.Read o = SpecMeshReaders.obj(obj), p = SpecMeshReaders.ply(ply);
        assertEquals(o.triangles(), p.triangles(), "the same triangles");
        assertArrayEquals(SpecMeshReaders.bounds(o), SpecMeshReaders.bounds(p), 1e-3, "in the stroke's frame, not centred");
        assertTrue(Files.readString(obj).contains(" 0\n"), "the OBJ as always: v x y 0");
    }
}
