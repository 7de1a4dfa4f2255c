package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.io.OutputFileException;
import org.teddyx.mesh.io.ObjModel;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.samples.Samples;
import org.teddyx.testing.MeshChecker;

/**
 * The command around the pipeline, with the stroke files replaced by built-in polygons: a figure
 * with arms (the teddy), a sleeve (the elongated sample), or an invalid stroke's one line.
 */
class InflateCommandTest {
    private static final StrokeSource BUILT_IN = file -> {
        String name = file.getFileName().toString();
        if (name.startsWith("bad")) {
            throw new InvalidStrokeException(name + ": segments 1 and 3 cross at (2.0, 1.5)");
        }
        return StrokePreparation.prepare(Samples.stroke(name.startsWith("arms") ? "teddy" : "elongated"), -1, true);
    };

    private record Result(int status, String out, String err) {}

    private static Result run(Command command, String... args) {
        String[] r = CliRun.run(command, args);
        return new Result(Integer.parseInt(r[0]), r[1], r[2]);
    }

    @Test
    void writesAClosedMeshWithNormalsAndTheParametersInTheHeader(@TempDir Path dir) throws Exception {
        Path obj = dir.resolve("arms.obj");
        // The thesis's route: its figure is the chordal arcs', so its header has their roughness.
        Result r = run(new InflateCommand(BUILT_IN), "arms.json", "--elevation", "2", "--elevation-mode", "teddy",
                "--roundness", "3", "--iterations", "5", "--faithful", "--report", "-o", obj.toString());
        assertEquals(0, r.status(), r.err());
        String text = Files.readString(obj);
        for (String expected : List.of("# TeddyX", "# generator = teddyx inflate", "# stroke = arms.json", "# elevation = 2.0",
                "# elevation-mode = teddy", "# roundness = 3", "# smooth = bspline", "# iterations = 5", "# roughness = ")) {
            assertTrue(text.contains(expected), "header lacks '" + expected + "'");
        }
        ObjModel model = ObjReader.read(obj);
        MeshChecker.assertWellFormed(model.mesh(), "the written figure");
        assertTrue(text.contains("\nvn ") && text.contains("//"), "normals and f v//vn faces");
        assertTrue(r.out().contains("vertices " + model.mesh().vertexCount()), r.out());
        assertTrue(r.out().contains("faces " + model.mesh().triangleCount()), r.out());
        assertTrue(r.out().contains("roughness "), r.out());
        try (var files = Files.list(dir)) {
            assertEquals(1, files.count(), "no temporary file left behind");
        }
    }

    @Test
    void teddysModeOnTheDefaultRoute_saysItsHeightsComeFromTheMedialRadius_andReportsNoAxisRoughness(@TempDir Path dir)
            throws Exception {
        Path obj = dir.resolve("arms.obj");
        Result r = run(new InflateCommand(BUILT_IN), "arms.json", "--elevation-mode", "teddy", "--report", "-o", obj.toString());
        assertEquals(0, r.status(), r.err());
        String text = Files.readString(obj);
        assertTrue(text.contains("# elevation-mode = teddy") && text.contains("# heights = medial radius"), text.substring(0, 600));
        assertFalse(text.contains("# roughness = "), "no chordal arcs, no roughness along them");
        assertFalse(r.out().contains("roughness "), r.out());
        MeshChecker.assertWellFormed(ObjReader.read(obj).mesh(), "the figure");
    }

    @Test
    void theThesissModeOnTheDefaultRoute_saysItsHeightsComeFromTheMedialRadiusScaledToTheThesissMeasure(@TempDir Path dir)
            throws Exception {
        Path obj = dir.resolve("arms.obj");
        Result r = run(new InflateCommand(BUILT_IN), "arms.json", "--report", "-o", obj.toString());
        assertEquals(0, r.status(), r.err());
        String text = Files.readString(obj);
        assertTrue(text.contains("# elevation-mode = thesis") && text.contains("# heights = medial radius scaled to the thesis's measure"),
                text.substring(0, 600));
        assertFalse(text.contains("# roughness = "), "no chordal arcs, no roughness along them");
        MeshChecker.assertWellFormed(ObjReader.read(obj).mesh(), "the figure");
    }

    @Test
    void theFigureIsBeautifiedUnlessFaithfulAndTheReportGivesItsQuality(@TempDir Path dir) throws Exception {
        Path plain = dir.resolve("plain.obj"), beautified = dir.resolve("beautified.obj");
        Result r0 = run(new InflateCommand(BUILT_IN), "arms.json", "--faithful", "--report", "-o", plain.toString());
        Result r1 = run(new InflateCommand(BUILT_IN), "arms.json", "--report", "-o", beautified.toString());
        assertEquals(0, r1.status(), r1.err());
        ObjModel model = ObjReader.read(beautified);
        MeshChecker.assertWellFormed(model.mesh(), "the beautified figure");
        assertTrue(Files.readString(beautified).contains("# route = beautified"));
        assertTrue(Files.readString(beautified).contains("# remeshing = isotropic"));
        assertTrue(Files.readString(plain).contains("# route = faithful"));
        assertFalse(Files.readString(plain).contains("# remeshing"));
        String quality = r1.out().lines().filter(l -> l.startsWith("quality: ")).findFirst().orElseThrow();
        assertTrue(quality.contains("triangles " + model.mesh().triangleCount() + ","), quality);
        assertTrue(quality.contains("closed manifold, genus 0, zero-area faces 0"), quality);
        double p5 = Double.parseDouble(quality.replaceAll(".*smallest angle min [0-9.]+ p5 ([0-9.]+) deg.*", "$1"));
        double plainP5 = Double.parseDouble(r0.out().lines().filter(l -> l.startsWith("quality: ")).findFirst().orElseThrow()
                .replaceAll(".*smallest angle min [0-9.]+ p5 ([0-9.]+) deg.*", "$1"));
        assertTrue(p5 >= 25 && p5 > plainP5, "smallest angle p5 " + plainP5 + " -> " + p5);
    }

    @Test
    void anInvalidStrokeExitsWithStatusTwoAndOneLineSayingWhere(@TempDir Path dir) throws Exception {
        Path obj = dir.resolve("out.obj");
        Result r = run(new InflateCommand(BUILT_IN), "bad.json", "-o", obj.toString());
        assertEquals(2, r.status());
        assertEquals("teddyx inflate: bad.json: segments 1 and 3 cross at (2.0, 1.5)", r.err().strip());
        assertFalse(Files.exists(obj));
    }

    @Test
    void badOptionsAreUsageErrors(@TempDir Path dir) throws Exception {
        String out = dir.resolve("o.obj").toString();
        assertTrue(run(new InflateCommand(BUILT_IN), "s.json", "--elevation", "-1", "-o", out).err()
                .contains("--elevation needs a number from 0.01 to 100, got '-1'"));
        assertTrue(run(new InflateCommand(BUILT_IN), "s.json", "--elevation-mode", "tall", "-o", out).err().contains("thesis or teddy"));
        assertTrue(run(new InflateCommand(BUILT_IN), "s.json", "--roundness", "x", "-o", out).err().contains("whole number"));
        assertTrue(run(new InflateCommand(BUILT_IN), "s.json", "--smooth", "laplace", "-o", out).err().contains("none or bspline"));
        assertTrue(run(new InflateCommand(BUILT_IN), "s.json").err().contains("-o OUT.obj"));
        assertTrue(run(new InflateCommand(BUILT_IN), "-o", out).err().contains("stroke"));
        assertEquals(2, run(new InflateCommand(BUILT_IN), "s.json", "--wobble", "-o", out).status());
    }

    @Test
    void theHumpsTableShowsRoughnessGrowingWithTheFactorAndSmoothingRemovingMostOfIt() throws Exception {
        Result r = run(new HumpsCommand(BUILT_IN), "sleeve.json");
        assertEquals(0, r.status(), r.err());
        String[] lines = r.out().strip().split("\n");
        assertEquals(5, lines.length, r.out());
        double previous = 0;
        for (int k = 1; k <= 4; k++) {
            String[] cells = lines[k].trim().split("\\s+");
            double raw = Double.parseDouble(cells[1]), smoothed = Double.parseDouble(cells[2]);
            assertTrue(raw > previous && smoothed < raw, lines[k]);
            previous = raw;
        }
    }

    /** A refinement can take long: an output that cannot be written is refused before any of it. */
    @Test
    void anOutputThatCannotBeWritten_isRefusedBeforeTheStrokeIsEvenRead(@TempDir Path dir) {
        int[] reads = {0};
        InflateCommand counting = new InflateCommand(file -> {
            reads[0]++;
            return BUILT_IN.polygon(file);
        });
        Path target = dir.resolve("no-such-folder").resolve("out.obj");
        OutputFileException e = assertThrows(OutputFileException.class,
                () -> CliRun.parsed(counting, "sleeve.dat", "--refine", "-o", target.toString()).run(
                        new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8),
                        new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8)));
        assertEquals(target.getParent() + ": no such directory", e.getMessage());
        assertEquals(0, reads[0], "the stroke was not read");
    }
}
