package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.mesh.io.ObjWriter;
import org.teddyx.testing.MeshChecker;

class ExtrudeCommandTest {
    @TempDir
    Path dir;

    @Test
    void aBaseOnTheFrontOfABallAndAnArmSilhouetteGiveAClosedFigureWithTheArmInFrontOrBehind() throws Exception {
        Path ball = dir.resolve("ball.obj"), base = dir.resolve("base.dat"), arm = dir.resolve("arm.dat");
        ObjWriter.write(Icosphere.create(4, 1), Map.of(), ball);
        Files.writeString(base, circle(0.3));
        // The arm seen from the side: out from the base's two ends to a round tip 1.2 away.
        Files.writeString(arm, "-0.3 0\n-0.25 0.6\n-0.15 1.0\n0 1.2\n0.15 1.0\n0.25 0.6\n0.3 0\n");
        Path front = dir.resolve("front.obj");
        String[] r = CliRun.run("extrude", ball.toString(), base.toString(), arm.toString(), "--report", "-o", front.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].contains("extruded from the front") && r[1].contains("closed manifold, genus 0"), r[1]);
        TriangleMesh made = ObjReader.read(front).mesh();
        MeshChecker.assertWellFormed(made, "the ball with an arm in front");
        assertTrue(MeshQuality.volume(made) > MeshQuality.volume(ObjReader.read(ball).mesh()));
        // The base faces +z: the arm stands out in front of the ball, as far as the silhouette reaches.
        assertEquals(1 + 1.2, made.bounds()[5], 0.1, "the arm's tip");
        assertTrue(Files.readString(front).contains("# surface = front"));

        Path behind = dir.resolve("behind.obj");
        r = CliRun.run("extrude", ball.toString(), base.toString(), arm.toString(), "--back", "-o", behind.toString());
        assertEquals("0", r[0], r[2]);
        TriangleMesh back = ObjReader.read(behind).mesh();
        MeshChecker.assertWellFormed(back, "the ball with an arm behind");
        assertEquals(-(1 + 1.2), back.bounds()[2], 0.1, "the arm's tip behind");
    }

    @Test
    void digDigsAWellIntoTheBallAsDeepAsTheSilhouetteAndAWellThroughItIsABadInputInOneLine() throws Exception {
        Path ball = dir.resolve("ball.obj"), base = dir.resolve("base.dat"), well = dir.resolve("well.dat"), out = dir.resolve("out.obj");
        ObjWriter.write(Icosphere.create(4, 1), Map.of(), ball);
        Files.writeString(base, circle(0.3));
        // The well seen from the side: from the base's two ends 0.8 into the ball, round-bottomed.
        Files.writeString(well, "-0.3 0\n-0.3 0.6\n-0.2 0.75\n0 0.8\n0.2 0.75\n0.3 0.6\n0.3 0\n");
        String[] r = CliRun.run("extrude", ball.toString(), base.toString(), well.toString(), "--dig", "--report", "-o", out.toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(r[1].contains("dug into the front") && r[1].contains("a cavity of") && r[1].contains("closed manifold, genus 0"), r[1]);
        TriangleMesh dug = ObjReader.read(out).mesh();
        MeshChecker.assertWellFormed(dug, "the ball with a well");
        assertTrue(MeshQuality.volume(dug) < MeshQuality.volume(ObjReader.read(ball).mesh()));
        // Nothing stands out: the ball's top is the well's lip, lowered a little by the rounding.
        assertTrue(dug.bounds()[5] < Math.sqrt(1 - 0.09) + 0.01, "the top " + dug.bounds()[5]);
        assertTrue(Files.readString(out).contains("# dig = true"));

        Path through = dir.resolve("through.dat"), none = dir.resolve("none.obj");
        Files.writeString(through, "-0.3 0\n-0.3 1.9\n0 2.1\n0.3 1.9\n0.3 0\n");
        r = CliRun.run("extrude", ball.toString(), base.toString(), through.toString(), "--dig", "-o", none.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("through.dat") && r[2].contains("would break through"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
        assertFalse(Files.exists(none));
    }

    @Test
    void aBaseBesideTheFigureAMissingSilhouetteOrACorruptFileIsABadInputInOneLine() throws Exception {
        Path ball = dir.resolve("ball.obj"), base = dir.resolve("base.dat"), arm = dir.resolve("arm.dat"), out = dir.resolve("out.obj");
        ObjWriter.write(Icosphere.create(3, 1), Map.of(), ball);
        Files.writeString(arm, "-0.3 0\n0 1\n0.3 0\n");
        Path beside = dir.resolve("beside.dat");
        Files.writeString(beside, "3 3\n3.5 3\n3.5 3.5\n");
        String[] r = CliRun.run("extrude", ball.toString(), beside.toString(), arm.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("beside.dat") && r[2].contains("misses the figure"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
        assertFalse(Files.exists(out));

        Files.writeString(base, circle(0.3));
        r = CliRun.run("extrude", ball.toString(), base.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("name the silhouette stroke"), r[2]);

        Path corrupt = dir.resolve("corrupt.dat");
        Files.writeString(corrupt, "0 0\n1 nan-ish\n");
        r = CliRun.run("extrude", ball.toString(), base.toString(), corrupt.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("corrupt.dat"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);

        Path far = dir.resolve("far.dat");
        Files.writeString(far, "0.6 0\n0.8 1\n0.9 0\n");
        r = CliRun.run("extrude", ball.toString(), base.toString(), far.toString(), "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("must start and end at the base loop"), r[2]);
        assertEquals(1, r[2].lines().count(), r[2]);
        assertFalse(Files.exists(out));

        r = CliRun.run("extrude", ball.toString(), base.toString(), arm.toString(), "--sideways", "-o", out.toString());
        assertEquals("2", r[0]);
        assertTrue(r[2].contains("unexpected argument"), r[2]);
    }

    private static String circle(double r) {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < 40; i++) {
            double a = 2 * Math.PI * i / 40;
            s.append(r * Math.cos(a)).append(' ').append(r * Math.sin(a)).append('\n');
        }
        return s.toString();
    }
}
