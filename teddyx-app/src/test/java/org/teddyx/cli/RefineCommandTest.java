package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.mesh.io.ObjWriter;
import org.teddyx.testing.TestFigures;

class RefineCommandTest {
    @TempDir
    Path dir;

    private record Run(int status, String out, String err) {}

    private static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int status = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void refineWritesTheRefinedMeshAndReportsQualityAndVolume() throws Exception {
        TriangleMesh in = TestFigures.cubeSphere(6);
        Path src = dir.resolve("in.obj"), dst = dir.resolve("out.obj");
        ObjWriter.write(in, Map.of(), src);
        Run r = run("refine", src.toString(), "--iterations", "3", "--report", "-o", dst.toString());
        assertEquals(0, r.status(), r.err());
        TriangleMesh out = ObjReader.read(dst).mesh();
        assertEquals(in.vertexCount(), out.vertexCount());
        assertEquals(in.triangleCount(), out.triangleCount());
        assertTrue(meanMinimumAngle(out) > meanMinimumAngle(in), "the refined file has better triangles");
        assertTrue(r.out().contains("minimum angle (degrees):"), r.out());
        assertTrue(r.out().contains("aspect ratio"), r.out());
        assertTrue(r.out().contains("volume: before"), r.out());
        assertTrue(r.out().contains("quality before: triangles " + in.triangleCount() + ", closed manifold"), r.out());
        assertTrue(r.out().matches("(?s).*quality after: .*smallest angle min [0-9.]+ p5 [0-9.]+ deg, dihedral p95 [0-9.]+ p99 [0-9.]+ "
                + "max [0-9.]+ deg, edge-length spread [0-9.]+, volume .*"), r.out());
        assertTrue(Files.readString(dst).contains("# iterations = 3"));
    }

    @Test
    void aCorruptFileIsABadInputNamingTheLine() throws Exception {
        Path src = dir.resolve("bad.obj");
        Files.writeString(src, "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n");
        Run r = run("refine", src.toString(), "-o", dir.resolve("o.obj").toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("bad.obj:3:"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertFalse(Files.exists(dir.resolve("o.obj")));
    }

    @Test
    void anOpenMeshIsABadInputNamingTheEdge() throws Exception {
        Path src = dir.resolve("open.obj");
        Files.writeString(src, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
        Run r = run("refine", src.toString(), "-o", dir.resolve("o.obj").toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("open.obj: edge ") && r.err().contains("not closed"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
    }

    @Test
    void missingOutputOrABadIterationCountIsAUsageError() throws Exception {
        Path src = dir.resolve("in.obj");
        ObjWriter.write(TestFigures.box(2), Map.of(), src);
        Run r = run("refine", src.toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("-o OUT.obj"), r.err());
        r = run("refine", src.toString(), "--iterations", "many", "-o", "x.obj");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("'many'"), r.err());
    }

    private static double meanMinimumAngle(TriangleMesh m) {
        return org.teddyx.mesh.Distribution.of(MeshQuality.minimumAngles(m)).mean();
    }
}
