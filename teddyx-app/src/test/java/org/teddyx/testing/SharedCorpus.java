package org.teddyx.testing;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Assumptions;

/** The shared corpus of others' polygons and meshes, beside the project; tests skip without it. */
public final class SharedCorpus {
    private SharedCorpus() {}

    /** The corpus folder {@code sub} (e.g. "meshes"), or the test is skipped when it is absent. */
    public static Path require(String sub) {
        String shared = System.getProperty("teddyx.shared");
        Path dir = shared == null ? null : Path.of(shared, "corpus", sub);
        Assumptions.assumeTrue(dir != null && Files.isDirectory(dir), "shared corpus absent: " + dir);
        return dir;
    }

    /** The corpus folder {@code sub} when it is there; for tests that check more with it and less without. */
    public static Optional<Path> find(String sub) {
        String shared = System.getProperty("teddyx.shared");
        Path dir = shared == null ? null : Path.of(shared, "corpus", sub);
        return dir != null && Files.isDirectory(dir) ? Optional.of(dir) : Optional.empty();
    }
}
