package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * An unusable native library cache (a HOME that is a file, say) does not stop {@code feel}: the
 * library goes to a per-user folder in the temporary directory, and one line says so; with no
 * usable folder at all, one line says why. The tests run as root, which ignores permission bits,
 * so the cache is made unusable by being a regular file where a folder must be.
 */
class NativeCacheFallbackTest {
    @TempDir
    Path tmp;

    @Test
    void anUnwritableCacheFallsBackToTheTemporaryFolder_sayingSoInOneLine() throws Exception {
        Path notAFolder = Files.writeString(tmp.resolve("home-is-a-file"), "");
        Path tmpdir = Files.createDirectory(tmp.resolve("tmpdir"));
        Path stroke = circle();
        ChildJvm.Result r = ChildJvm.run(List.of("-Duser.home=" + notAFolder, "-Dteddyx.falcon.cache=" + notAFolder.resolve("cache"),
                "-Djava.io.tmpdir=" + tmpdir, "-jar", ChildJvm.appJar().toString(), "feel", stroke.toString(), "--device", "simulated",
                "--seconds", "0.5"), Map.of("HOME", notAFolder.toString()), 120);
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("servo ticks"), r.out());
        List<String> lines = r.err().lines().toList();
        assertEquals(1, lines.size(), r.err());
        Path fallback = tmpdir.resolve("teddyx-" + System.getProperty("user.name"));
        assertEquals("teddyx: cannot write the native library cache " + notAFolder.resolve("cache") + " (not a directory); using "
                + fallback + " instead", lines.get(0));
        try (var files = Files.walk(fallback)) {
            assertEquals(1, files.filter(f -> f.getFileName().toString().equals("libfalconjni.so")).count());
        }
    }

    @Test
    void withNoWritableFolderAtAll_loadingFailsInOneLine() throws Exception {
        Path notAFolder = Files.writeString(tmp.resolve("not-a-folder"), "");
        ChildJvm.Result r = ChildJvm.run(List.of("-Duser.home=" + notAFolder, "-Dteddyx.falcon.cache=" + notAFolder.resolve("cache"),
                "-Djava.io.tmpdir=" + notAFolder, "-jar", ChildJvm.appJar().toString(), "devices"), Map.of("HOME", notAFolder.toString()), 60);
        assertEquals(1, r.status(), r.err());
        List<String> lines = r.err().lines().toList();
        assertEquals(1, lines.size(), r.err());
        assertTrue(lines.get(0).startsWith("teddyx devices: cannot write the native library to the cache "), lines.get(0));
        assertTrue(lines.get(0).contains("(not a directory)"), lines.get(0));
        assertFalse(r.err().toLowerCase(Locale.ROOT).contains("exception"), r.err());
    }

    private Path circle() throws Exception {
        StringBuilder points = new StringBuilder();
        for (int i = 0; i < 32; i++) {
            double a = 2 * Math.PI * i / 32;
            points.append(String.format(Locale.ROOT, "%.4f %.4f%n", 100 * Math.cos(a), 100 * Math.sin(a)));
        }
        return Files.writeString(tmp.resolve("circle.dat"), points);
    }
}
