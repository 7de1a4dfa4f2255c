package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.mesh.io.ObjWriter;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

class CutCommandTest {
    @TempDir
    Path dir;

    @Test
    void aStraightStrokeAcrossTheInflatedSampleCutsItInTwoAndKeepsTheSideAsked() throws Exception {
        Path figure = dir.resolve("teddy.obj"), stroke = dir.resolve("across.dat"), right = dir.resolve("right.obj"), left = dir.resolve("left.obj");
        Path teddy = dir.resolve("teddy.json");
        StrokeFiles.write(teddy, FigureStrokes.samples().stream().filter(s -> s.name().equals("teddy")).findFirst().orElseThrow().stroke());
        String[] made = CliRun.run("inflate", teddy.toString(), "-o", figure.toString());
        assertEquals("0", made[0], made[2]);
        TriangleMesh whole = ObjReader.read(figure).mesh();
        double[] b = whole.bounds();
        double midX = 0.5 * (b[0] + b[3]);
        // Straight down the figure's middle, drawn short: the cut runs on past both ends.
        Files.writeString(stroke, midX + " " + (b[1] + 0.4 * (b[4] - b[1])) + "\n" + midX + " " + (b[1] + 0.6 * (b[4] - b[1])) + "\n");
        String[] r = CliRun.run("cut", figure.toString(), stroke.toString(), "--sharp", "--report", "-o", right.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].contains("kept the right of the stroke") && r[1].contains("1 cut face"), r[1]);
        String[] l = CliRun.run("cut", figure.toString(), stroke.toString(), "--keep", "left", "--sharp", "-o", left.toString());
        assertEquals("0", l[0], l[2]);
        TriangleMesh kept = ObjReader.read(right).mesh(), other = ObjReader.read(left).mesh();
        MeshChecker.assertWellFormed(kept, "the right half");
        MeshChecker.assertWellFormed(other, "the left half");
        // Heading up, the right is +x.
        assertTrue(kept.bounds()[0] >= midX - 1e-9, "the right half keeps x >= the stroke's");
        assertTrue(other.bounds()[3] <= midX + 1e-9, "the left half keeps x <= the stroke's");
        double v = MeshQuality.volume(whole);
        assertEquals(v, MeshQuality.volume(kept) + MeshQuality.volume(other), 0.01 * v);
        assertTrue(Files.readString(right).contains("# kept = right of the stroke"));
        Path rounded = dir.resolve("rounded.obj");
        r = CliRun.run("cut", figure.toString(), stroke.toString(), "-o", rounded.toString());
        assertEquals("0", r[0], r[2]);
        MeshChecker.assertWellFormed(ObjReader.read(rounded).mesh(), "the rounded right half");
        assertTrue(MeshQuality.of(ObjReader.read(rounded).mesh()).dihedralMax() < 60, "the rounded rim has no crease");
    }

    @Test
    void aRimWhoseRoundingWouldFoldFurtherThanTheSharpOneIsLeftSharpAndSaysSo() throws Exception {
        // The corpus's kzer-za inflated and cut along a slanted line keeps, beside the part meant,
        // a sliver of a bar's corner: its band, graded finer at the rim, crosses nothing but folds
        // the wedge flat (179.8 degrees, a face of 0.1 degree) where the sharp wedge folds by 168.
        Path kzerZa = TestPolygons.corpus("polygons").resolve("kzer-za.dat");
        Path figure = dir.resolve("kzer-za.obj"), line = dir.resolve("slant.dat"), rounded = dir.resolve("rounded.obj"),
                sharp = dir.resolve("sharp.obj");
        assertEquals("0", CliRun.run("inflate", kzerZa.toString(), "-o", figure.toString())[0]);
        Files.writeString(line, "-1636.0769398923765 -2319.85833680478\n2499.795568976273 2988.1107913001574\n");
        String[] r = CliRun.run("cut", figure.toString(), line.toString(), "--report", "-o", rounded.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].contains("left sharp on 1 of 2 faces (rounding would cross or fold the figure)"), r[1]);
        assertEquals("0", CliRun.run("cut", figure.toString(), line.toString(), "--sharp", "-o", sharp.toString())[0]);
        MeshQuality q = MeshQuality.of(ObjReader.read(rounded).mesh()), s = MeshQuality.of(ObjReader.read(sharp).mesh());
        assertTrue(q.dihedralMax() <= s.dihedralMax() + 1e-9 && q.minAngle() > 5,
                "largest dihedral angle " + q.dihedralMax() + " (sharp " + s.dihedralMax() + "), smallest angle " + q.minAngle());
        assertTrue(q.dihedralP99() < s.dihedralP99(), "the other face rounded: dihedral p99 " + q.dihedralP99() + " against " + s.dihedralP99());
    }

    @Test
    void aStrokeBesideTheFigureABadSideOrACorruptFileIsABadInputInOneLine() throws Exception {
        Path figure = dir.resolve("ball.obj"), beside = dir.resolve("beside.dat"), out = dir.resolve("out.obj");
        ObjWriter.write(Icosphere.create(3, 1), Map.of(), figure);
        Files.writeString(beside, "5 -1\n5 1\n");
        String[] r = CliRun.run("cut", figure.toString(), beside.toString(), "--keep", "left", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("does not cut the figure"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
        assertFalse(Files.exists(out));

        r = CliRun.run("cut", figure.toString(), beside.toString(), "--keep", "up", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--keep takes right or left"), r[2]);

        Path corrupt = dir.resolve("corrupt.dat");
        Files.writeString(corrupt, "0 0\n1 nan-ish\n");
        r = CliRun.run("cut", figure.toString(), corrupt.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("corrupt.dat"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);

        r = CliRun.run("cut", figure.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("name the cutting stroke"), r[2]);
        assertFalse(Files.exists(out));
    }

    @Test
    void aScribbleAlongASharpCutSmoothsItsCreaseFromTheCommandLine() throws Exception {
        Path ball = dir.resolve("ball.obj"), stroke = dir.resolve("down.dat"), cut = dir.resolve("cut.obj"), smooth = dir.resolve("smooth.obj");
        ObjWriter.write(Icosphere.create(4, 1), Map.of(), ball);
        Files.writeString(stroke, "0.3 -0.5\n0.3 0.5\n");
        String[] r = CliRun.run("cut", ball.toString(), stroke.toString(), "--keep", "left", "--sharp", "-o", cut.toString());
        assertEquals("0", r[0], r[2]);
        // The scribble runs the whole length of the rim, which the cut's short stroke does not.
        Path scribble = dir.resolve("scribble.dat");
        Files.writeString(scribble, "0.3 -1.2\n0.3 1.2\n");
        r = CliRun.run("smooth", cut.toString(), scribble.toString(), "--radius", "0.15", "--report", "-o", smooth.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].contains("vertices under the brush (radius 0.1500, 30 rounds)"), r[1]);
        TriangleMesh before = ObjReader.read(cut).mesh(), after = ObjReader.read(smooth).mesh();
        MeshChecker.assertWellFormed(after, "the smoothed cut");
        assertTrue(MeshQuality.of(after).dihedralMax() < 0.7 * MeshQuality.of(before).dihedralMax());
        Path ply = dir.resolve("smooth.ply");
        r = CliRun.run("smooth", cut.toString(), scribble.toString(), "--format", "ply", "-o", ply.toString());
        assertEquals("0", r[0], r[2]);
        assertEquals("ply", java.nio.file.Files.readString(ply, java.nio.charset.StandardCharsets.ISO_8859_1).substring(0, 3));
        r = CliRun.run("smooth", cut.toString(), stroke.toString(), "--rounds", "0", "-o", smooth.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("--rounds needs a whole number from 1 to 1000"), r[2]);
    }
}
