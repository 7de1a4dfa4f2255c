package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --inflation chordal|poisson} on inflate, and humps refusing the inflation that has no axis. */
class InflationOptionTest {
    private static final String TEDDY = Path.of("src/main/resources/org/teddyx/samples/teddy.json").toAbsolutePath().toString();

    @Test
    void inflatePoisson_writesAClosedFigureAndTheHeaderSaysSo_withoutAnAxisRoughness(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("p.obj");
        String[] r = run("inflate", TEDDY, "--inflation", "poisson", "--report", "-o", out.toString());
        assertEquals("0", r[0], r[2]);
        String obj = Files.readString(out);
        assertTrue(obj.contains("# inflation = poisson\n"), obj.substring(0, 300));
        assertFalse(obj.contains("roughness"), "the Poisson figure has no axis to be rough along");
        assertTrue(r[1].contains("quality: ") && r[1].contains("closed manifold, genus 0"), r[1]);
        assertFalse(r[1].contains("roughness"), r[1]);

        String[] chordal = run("inflate", TEDDY, "-o", dir.resolve("c.obj").toString());
        assertEquals("0", chordal[0], chordal[2]);
        assertTrue(Files.readString(dir.resolve("c.obj")).contains("# inflation = chordal\n"));
    }

    @Test
    void anUnknownInflationAndHumpsOfThePoissonOne_areUsageErrorsInOneLine() {
        String[] r = run("inflate", TEDDY, "--inflation", "balloon", "-o", "x.obj");
        assertEquals("2", r[0]);
        assertEquals("teddyx inflate: unknown inflation 'balloon' (chordal or poisson) (see teddyx inflate --help)" + System.lineSeparator(), r[2]);
        r = run("humps", TEDDY, "--inflation", "poisson");
        assertEquals("2", r[0]);
        assertEquals(1, r[2].strip().split("\n").length, r[2]);
        assertTrue(r[2].startsWith("teddyx humps: --inflation poisson: the humps are measured along the chordal axis"), r[2]);
    }
}
