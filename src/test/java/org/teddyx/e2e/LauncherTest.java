package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The {@code ./teddyx} launcher script, run from another folder as a user runs it. */
class LauncherTest {

    @Test
    void relativePathsAreResolvedAgainstTheCallersDirectoryNotTheProjectRoot(@TempDir Path dir)
            throws IOException, InterruptedException {
        Files.writeString(dir.resolve("relative-square.dat"), "0 0\n100 0\n100 100\n0 100\n");
        Path launcher = Path.of(System.getProperty("teddyx.root"), "teddyx").toAbsolutePath().normalize();
        ProcessBuilder pb = new ProcessBuilder("bash", launcher.toString(),
                "triangulate", "relative-square.dat", "-o", "square.obj");
        pb.directory(dir.toFile());
        pb.environment().put("TEDDYX_APP_JAR", Path.of(System.getProperty("teddyx.appJar")).toAbsolutePath().toString());
        pb.environment().put("TEDDYX_JAVA_OPTS", "");
        pb.redirectErrorStream(true);
        Process p = pb.start();
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "the launcher did not finish");
        assertEquals(0, p.exitValue(), out);
        assertTrue(Files.readString(dir.resolve("square.obj")).contains("f "), "no triangles written in the caller's folder");
    }
}
