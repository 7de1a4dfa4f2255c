package org.teddyx.testing;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.io.ObjReader;

/** The checker on others' meshes whose topology the corpus notes record (skips without the corpus). */
class MeshCheckerCorpusTest {
    @Test
    void closedGenusZeroCorpusMeshesPass() throws Exception {
        Path meshes = SharedCorpus.require("meshes");
        for (String name : List.of("libigl-cube.obj", "cheburashka.obj")) {
            assertEquals(List.of(), MeshChecker.problems(ObjReader.read(meshes.resolve(name)).mesh()), name);
        }
    }

    @Test
    void theCowsPinchedVertexIsFound() throws Exception {
        // The corpus notes: closed and edge-manifold, but Euler characteristic 1, so pinched somewhere.
        Path meshes = SharedCorpus.require("meshes");
        List<String> problems = MeshChecker.problems(ObjReader.read(meshes.resolve("cow.obj")).mesh());
        assertTrue(problems.stream().anyMatch(p -> p.contains("pinched") || p.contains("Euler")), problems.toString());
    }
}
