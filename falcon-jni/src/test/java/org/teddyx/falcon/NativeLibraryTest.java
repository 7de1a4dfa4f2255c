package org.teddyx.falcon;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

class NativeLibraryTest {

    @Test
    void nativeCallReportsTheBuildVersionAndLinkedLibraries() {
        String description = HDAL.nativeLibraryVersion();
        assertTrue(description.startsWith("falconjni " + NativeLibrary.version() + " "), description);
        assertTrue(description.matches(".*libusb 1\\.\\d+\\.\\d+, hidapi 0\\.\\d+\\.\\d+.*"), description);
    }

    @Test
    void libraryIsExtractedIntoAVersionedCacheFolderWithTheJarsChecksum() throws Exception {
        Path loaded = NativeLibrary.load();
        assertTrue(loaded.startsWith(NativeLibrary.cacheRoot().resolve("falcon-jni-" + NativeLibrary.version())), loaded.toString());
        byte[] packed;
        try (var in = NativeLibrary.class.getClassLoader().getResourceAsStream(NativeLibrary.resourceName())) {
            packed = in.readAllBytes();
        }
        assertEquals(NativeLibrary.sha256(packed), NativeLibrary.sha256(Files.readAllBytes(loaded)));
    }
}
