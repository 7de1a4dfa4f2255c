package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The native library loads from a copy of the falcon-jni jar alone, on a "machine" whose cache
 * has never seen it: a fresh JVM with only that jar on its class path and an empty cache folder.
 */
class NativeLibraryFromJarTest {
    @TempDir
    Path tmp;

    @Test
    void aCleanCopyOfTheJarExtractsItsLibraryAndAnswersANativeCall() throws Exception {
        Path jar = copyJar();
        Path cache = tmp.resolve("cache");
        ChildJvm.Result r = runHdalMain(jar, cache);
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().matches("falconjni \\S+ \\(libusb 1\\.\\d+\\.\\d+, hidapi 0\\.\\d+\\.\\d+\\)\\R?"), r.out());

        Path extracted = onlyLibraryUnder(cache);
        assertTrue(extracted.getParent().getParent().getFileName().toString().startsWith("falcon-jni-"),
                "cache folder is versioned: " + extracted);
        assertArrayEquals(libraryInJar(jar), Files.readAllBytes(extracted));
    }

    @Test
    void aCachedLibraryWhoseChecksumDiffersIsExtractedAgain() throws Exception {
        Path jar = copyJar();
        Path cache = tmp.resolve("cache");
        assertEquals(0, runHdalMain(jar, cache).status());
        Path extracted = onlyLibraryUnder(cache);
        Files.write(extracted, new byte[] {0x7f, 'E', 'L', 'F', 0});   // a damaged copy
        ChildJvm.Result r = runHdalMain(jar, cache);
        assertEquals(0, r.status(), r.err());
        assertArrayEquals(libraryInJar(jar), Files.readAllBytes(extracted));
    }

    @Test
    void theOverridePropertyLoadsTheGivenFileAndNamesItWhenItIsMissing() throws Exception {
        Path jar = copyJar();
        Path missing = tmp.resolve("no-such-lib.so");
        ChildJvm.Result r = ChildJvm.run(List.of("-Dteddyx.falcon.library=" + missing, "-cp", jar.toString(),
                "org.teddyx.falcon.HDAL"), Map.of(), 60);
        assertFalse(r.status() == 0);
        assertTrue(r.err().contains(missing.toString()), r.err());
    }

    private Path copyJar() throws Exception {
        Path built = Path.of(System.getProperty("teddyx.falconJniJar"));
        assertTrue(Files.isRegularFile(built), "falcon-jni jar not built: " + built + " (run mvn verify)");
        Path copy = tmp.resolve("elsewhere").resolve("falcon-jni.jar");
        Files.createDirectories(copy.getParent());
        Files.copy(built, copy);
        return copy;
    }

    private ChildJvm.Result runHdalMain(Path jar, Path cache) throws Exception {
        return ChildJvm.run(List.of("-Xcheck:jni", "-Dteddyx.falcon.cache=" + cache, "-cp", jar.toString(),
                "org.teddyx.falcon.HDAL"), Map.of(), 60);
    }

    private static byte[] libraryInJar(Path jar) throws Exception {
        try (ZipFile z = new ZipFile(jar.toFile())) {
            var e = z.getEntry("natives/linux/x86_64/libfalconjni.so");
            assertTrue(e != null, "jar lacks natives/linux/x86_64/libfalconjni.so");
            return z.getInputStream(e).readAllBytes();
        }
    }

    private static Path onlyLibraryUnder(Path cache) throws Exception {
        try (Stream<Path> s = Files.walk(cache)) {
            List<Path> libs = s.filter(p -> p.getFileName().toString().equals("libfalconjni.so")).toList();
            assertEquals(1, libs.size(), "libraries under the cache: " + libs);
            return libs.get(0);
        }
    }
}
