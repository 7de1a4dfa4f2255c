package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code -o /dev/stdout} with the standard output redirected into a file: /dev/stdout is a /proc
 * link to that file, and an atomic write through it would rename a new file over the one the
 * shell redirected into. It is refused in one line and the redirection's file stays as it was.
 */
class StandardOutputAsOutputTest {
    @TempDir
    Path tmp;

    @Test
    void outputToTheStandardOutputRedirectedIntoAFile_isRefused_andTheFileIsLeftAlone() throws Exception {
        Path stroke = Files.writeString(tmp.resolve("square.dat"), "0 0\n10 0\n10 10\n0 10\n");
        Path redirected = tmp.resolve("redirected.obj"), errors = tmp.resolve("errors.txt");
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                ChildJvm.appJar().toString(), "triangulate", stroke.toString(), "-o", "/dev/stdout")
                .redirectOutput(redirected.toFile()).redirectError(errors.toFile()).start();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the command did not end");
        String err = Files.readString(errors, StandardCharsets.UTF_8);
        assertEquals(2, p.exitValue(), err);
        assertEquals("teddyx triangulate: /dev/stdout: is an open file descriptor, not a regular file" + System.lineSeparator(), err);
        assertTrue(Files.isRegularFile(redirected));
        assertEquals(0, Files.size(redirected), "nothing renamed over the redirection");
    }
}
