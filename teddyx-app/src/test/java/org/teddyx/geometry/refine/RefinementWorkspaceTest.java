package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.refine.Figures.Figure;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.TestFigures;

/**
 * What the fast path must not change: refinement by the normal equations moves every vertex
 * where refinement by QR does, and a refiner's reused workspace (normals, quadrics) neither
 * allocates nor remembers anything from one local refinement to the next.
 */
class RefinementWorkspaceTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    static List<Figure> all() {
        return Figures.all();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("all")
    void theNormalEquationsRefineAFigureAsQrDoes(Figure figure) {
        TriangleMesh fast = QuadricRefiner.refine(figure.mesh(), RefineOptions.defaults());
        TriangleMesh qr = QuadricRefiner.refine(figure.mesh(), RefineOptions.defaults().withFitSolver(QuadricFit.Solver.QR));
        double size = 0;
        for (double c : qr.positions()) {
            size = Math.max(size, Math.abs(c));
        }
        assertArrayEquals(qr.positions(), fast.positions(), 1e-12 * size, figure.toString());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("all")
    void aLocalRefinementOfEveryVertexIsTheGlobalRefinement(Figure figure) {
        // Five passes: each must see the positions the one before it left, not stale normals.
        HalfEdgeMesh local = HalfEdgeMesh.of(figure.mesh()), global = HalfEdgeMesh.of(figure.mesh());
        SharpEdges sharp = SharpEdges.detect(local, SharpEdges.THESIS_ANGLE);
        int[] every = new int[local.vertexSlots()];
        for (int v = 0; v < every.length; v++) {
            every[v] = v;
        }
        new QuadricRefiner(RefineOptions.defaults()).refineLocal(local, every, sharp);
        QuadricRefiner.refine(global, sharp, RefineOptions.defaults(), k -> { });
        assertArrayEquals(global.copyPositions(), local.copyPositions(), 0, figure.toString());
    }

    @Test
    void aLocalRefinementAllocatesNothingOnceItsWorkspaceIsBuilt() {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(TestFigures.cubeSphere(30));
        SharpEdges sharp = SharpEdges.detect(mesh, SharpEdges.THESIS_ANGLE);
        int[] patch = patch(mesh.vertexSlots() / 3, 200);
        QuadricRefiner refiner = new QuadricRefiner(RefineOptions.defaults());
        double[] start = mesh.copyPositions();
        Runnable step = () -> {
            mesh.setPositions(start);
            refiner.refineLocal(mesh, patch, sharp);
        };
        for (int i = 0; i < 300; i++) {
            step.run();
        }
        long idle = allocatedAround(() -> { });
        long used = allocatedAround(() -> {
            for (int i = 0; i < 100; i++) {
                step.run();
            }
        });
        assertEquals(idle, used, "bytes allocated by 100 local refinements beyond the measurement's own");
    }

    @Test
    void aLocalRefinementAfterAnEditIsWhatAFreshRefinerGives() {
        // The same refiner before and after an edit (a bump pushed out, sharp edges redetected)
        // against a new one on the edited mesh: nothing of the first run may linger.
        TriangleMesh figure = TestFigures.cutBox(8, 0.6);
        HalfEdgeMesh reused = HalfEdgeMesh.of(figure), fresh = HalfEdgeMesh.of(figure);
        SharpEdges sharpReused = SharpEdges.detect(reused, SharpEdges.THESIS_ANGLE);
        SharpEdges sharpFresh = SharpEdges.detect(fresh, SharpEdges.THESIS_ANGLE);
        int[] patch = new int[reused.vertexSlots() / 2];
        for (int i = 0; i < patch.length; i++) {
            patch[i] = 2 * i;
        }
        QuadricRefiner refiner = new QuadricRefiner(RefineOptions.defaults());
        refiner.refineLocal(reused, patch, sharpReused);
        fresh.setPositions(reused.copyPositions());
        int[] bump = {patch[3], patch[4], patch[5] + 1};
        for (HalfEdgeMesh m : List.of(reused, fresh)) {
            for (int v : bump) {
                m.setPosition(v, 1.04 * m.x(v), 1.04 * m.y(v), 1.04 * m.z(v));
            }
        }
        sharpReused.redetectAround(reused, bump);
        sharpFresh.redetectAround(fresh, bump);
        refiner.refineLocal(reused, patch, sharpReused);
        new QuadricRefiner(RefineOptions.defaults()).refineLocal(fresh, patch, sharpFresh);
        assertArrayEquals(fresh.copyPositions(), reused.copyPositions(), 0);
        assertTrue(sharpReused.count() > 0);
    }

    private static long allocatedAround(Runnable r) {
        long id = Thread.currentThread().getId();
        long before = THREADS.getThreadAllocatedBytes(id);
        r.run();
        return THREADS.getThreadAllocatedBytes(id) - before;
    }

    /** {@code size} consecutive vertex numbers from {@code first}: a band of the cube sphere. */
    private static int[] patch(int first, int size) {
        int[] p = new int[size];
        for (int i = 0; i < size; i++) {
            p[i] = first + i;
        }
        return p;
    }
}
