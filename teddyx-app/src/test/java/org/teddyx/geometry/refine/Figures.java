package org.teddyx.geometry.refine;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import org.teddyx.testing.TestFigures;

/**
 * The named figures the refinement properties are checked on. Smooth ones are uneven or
 * stretched on purpose; sharp ones have creases the refinement must keep. Inflated figures join
 * the smooth list by name once the inflation stage is in.
 */
final class Figures {
    private Figures() {}

    record Figure(String name, TriangleMesh mesh) {
        @Override
        public String toString() {
            return name;
        }
    }

    /** Figures whose surface is smooth everywhere but whose triangles are poor. */
    static List<Figure> smooth() {
        return List.of(
                new Figure("jittered icosphere", TestFigures.jitteredSphere(3, 0.45, 42)),
                new Figure("stretched ellipsoid", TestFigures.ellipsoid(3, 1, 1, 3)),
                new Figure("cube sphere", TestFigures.cubeSphere(10)));
    }

    /** Figures with sharp edges: a box, a box cut by a slanted plane, and the corpus fandisk when present. */
    static List<Figure> sharp() {
        List<Figure> all = new ArrayList<>(List.of(
                new Figure("box", TestFigures.box(6)),
                new Figure("cut box", TestFigures.cutBox(8, 0.6))));
        corpus("fandisk.obj").ifPresent(all::add);
        return all;
    }

    static List<Figure> all() {
        List<Figure> all = new ArrayList<>(smooth());
        all.addAll(sharp());
        return all;
    }

    static java.util.Optional<Figure> corpus(String name) {
        String shared = System.getProperty("teddyx.shared");
        if (shared == null) {
            return java.util.Optional.empty();
        }
        Path file = Path.of(shared, "corpus", "meshes", name);
        if (!Files.isRegularFile(file)) {
            return java.util.Optional.empty();
        }
        try {
            return java.util.Optional.of(new Figure(name, ObjReader.read(file).mesh()));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
