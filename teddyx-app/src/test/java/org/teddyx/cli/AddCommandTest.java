package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.mesh.io.ObjWriter;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

class AddCommandTest {
    @TempDir
    Path dir;

    @Test
    void aCircleOverTheInflatedSampleAddsAPartInFrontAndOneBehindIntoOneClosedFigure() throws Exception {
        Path teddy = dir.resolve("teddy.json"), figure = dir.resolve("teddy.obj"), circle = dir.resolve("belly.dat");
        StrokeFiles.write(teddy, FigureStrokes.samples().stream().filter(s -> s.name().equals("teddy")).findFirst().orElseThrow().stroke());
        String[] made = CliRun.run("inflate", teddy.toString(), "-o", figure.toString());
        assertEquals("0", made[0], made[2]);
        TriangleMesh whole = ObjReader.read(figure).mesh();
        double[] b = whole.bounds();
        double cx = 0.5 * (b[0] + b[3]), cy = b[1] + 0.4 * (b[4] - b[1]), r = 0.15 * (b[3] - b[0]);
        writeCircle(circle, cx, cy, r);
        for (String depth : new String[] {"front", "back"}) {
            Path out = dir.resolve(depth + ".obj");
            String[] run = CliRun.run("add", figure.toString(), circle.toString(), "--depth", depth, "--report", "-o", out.toString());
            assertEquals("0", run[0], run[2]);
            assertTrue(run[1].contains("joined:") && run[1].contains("(" + depth + ")"), run[1]);
            TriangleMesh joined = ObjReader.read(out).mesh();
            MeshChecker.assertWellFormed(joined, "the teddy with a part " + depth);
            double[] j = joined.bounds();
            if (depth.equals("front")) {
                assertTrue(j[5] > b[5] + 0.1 * r, "the part stands out in front: " + j[5] + " against " + b[5]);
            } else {
                assertTrue(j[2] < b[2] - 0.1 * r, "the part stands out behind: " + j[2] + " against " + b[2]);
            }
            assertTrue(MeshQuality.volume(joined) > MeshQuality.volume(whole), "the part adds volume");
            // The part lies over the circle in the figure's frame: the vertex standing out farthest is within it.
            int far = 0;
            for (int v = 0; v < joined.vertexCount(); v++) {
                boolean farther = depth.equals("front") ? joined.z(v) > joined.z(far) : joined.z(v) < joined.z(far);
                far = farther ? v : far;
            }
            assertTrue(Math.hypot(joined.x(far) - cx, joined.y(far) - cy) < r, "the part stands over the circle, not at "
                    + joined.x(far) + " " + joined.y(far));
            assertTrue(Files.readString(out).contains("# depth = " + depth), "the header says the depth");
        }
    }

    @Test
    void aStrokeBesideTheFigureABadDepthOrAMissingStrokeIsABadInputInOneLine() throws Exception {
        Path ball = dir.resolve("ball.obj"), beside = dir.resolve("beside.dat"), over = dir.resolve("over.dat"), out = dir.resolve("out.obj");
        ObjWriter.write(Icosphere.create(4, 1), Map.of(), ball);
        writeCircle(beside, 5, 0, 0.5);
        writeCircle(over, 0.5, 0, 0.5);
        String[] r = CliRun.run("add", ball.toString(), beside.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("does not overlap the figure"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
        assertFalse(Files.exists(out));

        r = CliRun.run("add", ball.toString(), over.toString(), "--depth", "40", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("does not overlap the figure"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);

        r = CliRun.run("add", ball.toString(), over.toString(), "--depth", "sideways", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--depth takes front, back, through or a z offset"), r[2]);

        r = CliRun.run("add", ball.toString(), over.toString(), "--blend", "-1", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--blend"), r[2]);

        r = CliRun.run("add", ball.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("name the new part's stroke"), r[2]);
        assertFalse(Files.exists(out));

        Path bow = dir.resolve("bow.dat");
        Files.writeString(bow, "0 0\n1 1\n1 0\n0 1\n");
        r = CliRun.run("add", ball.toString(), bow.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("bow.dat") && r[2].contains("crosses itself") && r[2].contains("(1.0, 1.0)"),
                "the error quotes the file's own coordinates: " + r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);

        Path open = dir.resolve("open.obj");
        ObjWriter.write(new TriangleMesh(new double[] {-1, -1, 0, 1, -1, 0, 0, 1, 0}, new int[] {0, 1, 2}), Map.of(), open);
        r = CliRun.run("add", open.toString(), over.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("the figure is not a closed manifold mesh"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);

        Path line = dir.resolve("line.dat");
        Files.writeString(line, "0 0\n0.5 0\n");
        r = CliRun.run("add", ball.toString(), line.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("line.dat"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
    }

    private static void writeCircle(Path file, double cx, double cy, double r) throws Exception {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < 48; i++) {
            double a = 2 * Math.PI * i / 48 + 0.001 * Math.sin(7.0 * i);
            s.append(String.format(Locale.ROOT, "%.9f %.9f%n", cx + r * Math.cos(a), cy + r * Math.sin(a)));
        }
        Files.writeString(file, s.toString());
    }
}
