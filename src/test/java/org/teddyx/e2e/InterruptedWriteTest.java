package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * A write interrupted by SIGTERM or SIGINT (Ctrl-C) leaves no temporary file behind and the old
 * file as it was: a child JVM starts a write, says so, and is signalled in the middle of it.
 */
class InterruptedWriteTest {
    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"TERM", "INT"})
    void aSignalMidWriteLeavesNoTemporary_andTheOldFileWhole(String signal) throws Exception {
        Path target = Files.writeString(dir.resolve("figure.obj"), "the old figure");
        // Through env --default-signal: a test run started in the background (as CI may start it)
        // inherits SIGINT ignored, as a shell without job control leaves it for background jobs,
        // and the JVM keeps an ignored SIGINT ignored. A user's Ctrl-C reaches a process whose
        // SIGINT is not ignored: the child starts as such a one.
        Process child = new ProcessBuilder("env", "--default-signal=INT,TERM", Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), SlowWriteMain.class.getName(), target.toString())
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(child.getInputStream(), StandardCharsets.UTF_8));
            assertEquals("writing", out.readLine(), "the child's barrier line");
            assertEquals(1, temporaries().size(), "mid-write, the temporary is there: " + temporaries());
            if (signal.equals("TERM")) {
                child.destroy();
            } else {
                assertEquals(0, new ProcessBuilder("kill", "-INT", Long.toString(child.pid())).inheritIO().start().waitFor());
            }
            assertTrue(child.waitFor(60, TimeUnit.SECONDS), "the child did not end on SIG" + signal);
        } finally {
            child.destroyForcibly();
        }
        assertEquals(128 + (signal.equals("TERM") ? 15 : 2), child.exitValue());
        assertTrue(temporaries().isEmpty(), "left behind: " + temporaries());
        assertEquals("the old figure", Files.readString(target));
    }

    private List<Path> temporaries() throws Exception {
        try (Stream<Path> files = Files.list(dir)) {
            return files.filter(f -> !f.getFileName().toString().equals("figure.obj")).toList();
        }
    }
}
