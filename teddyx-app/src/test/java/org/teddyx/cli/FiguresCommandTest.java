package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./teddyx figures -o DIR}: the output folder is checked before any picture is drawn. */
class FiguresCommandTest {
    @Test
    void anOutputFolderThatIsAFile_isRefusedInOneLine_beforeAnyPictureIsDrawn(@TempDir Path dir) throws Exception {
        Path stroke = Files.writeString(dir.resolve("square.dat"), "0 0\n10 0\n10 10\n0 10\n");
        Path file = Files.writeString(dir.resolve("pictures"), "not a folder");
        String[] r = run("figures", stroke.toString(), "-o", file.toString());
        assertEquals("2", r[0], r[2]);
        assertEquals("teddyx figures: " + file + ": not a directory" + System.lineSeparator(), r[2]);
        assertEquals("", r[1]);
        assertEquals("not a folder", Files.readString(file));

        Path under = file.resolve("deeper");
        r = run("figures", stroke.toString(), "-o", under.toString());
        assertEquals("2", r[0], r[2]);
        assertEquals("teddyx figures: " + file + ": not a directory" + System.lineSeparator(), r[2]);
    }

    @Test
    void theThreeDimensionalIllustrationsCanBeMadeFromTheThesissTriangulation(@TempDir Path dir) throws Exception {
        String[] r = run("figures", "--method", "thesis", "-o", dir.toString());
        assertEquals("0", r[0], r[2]);
        for (String name : new String[] {"illustration-19-mesh-construction.png", "illustration-21-igarashi-triangulation.png",
            "illustration-23-igarashi-after-smoothing.png", "illustration-26-bean-after-smoothing.png", "illustration-20-humps.txt"}) {
            assertTrue(Files.size(dir.resolve(name)) > 0, name);
        }
        Path stroke = Files.writeString(dir.resolve("square.dat"), "0 0\n10 0\n10 10\n0 10\n");
        r = run("figures", stroke.toString(), "--method", "thesis", "-o", dir.resolve("one").toString());
        assertEquals("2", r[0]);
        assertEquals("teddyx figures: --method chooses what Illustrations 19-26 inflate: it goes without a STROKE (see teddyx figures --help)"
                + System.lineSeparator(), r[2]);
    }
}
