package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * The binding under {@code -Xcheck:jni}: the JVM checks every JNI call (pending exceptions,
 * reference kinds, local frame capacity) and prints a warning for each misuse, which would not
 * fail a test by itself. So a child JVM runs {@link JniExercise} and its output is searched.
 */
class CheckJniTest {

    @Test
    void everyJniPathRunsWithoutACheckJniWarning() throws Exception {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-Xcheck:jni");
        for (String property : List.of(NativeLibrary.CACHE_PROPERTY, NativeLibrary.PATH_PROPERTY)) {
            String value = System.getProperty(property);
            if (value != null) {
                cmd.add("-D" + property + "=" + value);
            }
        }
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(JniExercise.class.getName());
        Path log = Files.createTempFile("check-jni", ".log");
        try {
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
            p.getOutputStream().close();
            assertTrue(p.waitFor(120, TimeUnit.SECONDS), "the child JVM did not finish");
            String output = Files.readString(log, StandardCharsets.UTF_8);
            assertEquals(0, p.exitValue(), output);
            assertTrue(output.contains("live refs 0"), output);
            // The one line the exercise expects: its throwing op, reported by the binding.
            assertTrue(output.contains("falconjni: servo op"), output);
            assertFalse(output.contains("WARNING in native method"), output);
            assertFalse(output.contains("FATAL ERROR in native method"), output);
            assertFalse(output.contains("JNI local refs"), output);
            assertFalse(output.toLowerCase(java.util.Locale.ROOT).contains("warning"), output);
        } finally {
            Files.deleteIfExists(log);
        }
    }
}
