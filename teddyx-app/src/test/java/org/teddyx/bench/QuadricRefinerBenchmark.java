package org.teddyx.bench;

import java.util.ArrayDeque;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.refine.QuadricFit;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.RefineOptions;
import org.teddyx.geometry.refine.SharpEdges;
import org.teddyx.testing.TestFigures;

/**
 * Quadric refinement beside its peer, plain uniform Laplacian smoothing of the same vertices
 * (Jacobi, on as many threads): one global pass over a 99,372-triangle figure (a box of 91 x 91
 * squares a side blown onto a sphere), and one local pass over a 200-vertex patch of it, what one
 * sculpting step touches. Positions are reset before each call, so every call does the same work.
 * The quadric benchmarks run once per fit solver: the normal equations (what refinement uses)
 * and the Householder QR they fall back to, which was the only solver before them.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class QuadricRefinerBenchmark {
    private static final RefineOptions ONE_PASS = RefineOptions.defaults().withIterations(1);

    HalfEdgeMesh mesh;
    SharpEdges sharp;
    double[] start;
    int[] patch;

    /** The quadric benchmarks' solver, a state of its own so that the Laplacian peers run once. */
    @State(Scope.Benchmark)
    public static class Fit {
        @Param({"NORMAL_EQUATIONS", "QR"})
        QuadricFit.Solver solver;
        RefineOptions options;
        QuadricRefiner local;

        @Setup
        public void setup() {
            options = ONE_PASS.withFitSolver(solver);
            local = new QuadricRefiner(options);
        }
    }

    @Setup
    public void setup() {
        mesh = HalfEdgeMesh.of(TestFigures.cubeSphere(91));
        sharp = SharpEdges.detect(mesh, ONE_PASS.sharpAngle());
        start = mesh.copyPositions();
        patch = patch(mesh, mesh.vertexSlots() / 3, 200);
    }

    @Setup(Level.Invocation)
    public void reset() {
        mesh.setPositions(start);
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    public HalfEdgeMesh globalQuadricPass(Fit fit) {
        QuadricRefiner.refine(mesh, sharp, fit.options, k -> { });
        return mesh;
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    public HalfEdgeMesh globalLaplacianPass() {
        double[] xyz = mesh.copyPositions(), out = xyz.clone();
        IntStream.range(0, mesh.vertexSlots()).parallel().forEach(v -> laplacian(mesh, xyz, v, out, v));
        mesh.setPositions(out);
        return mesh;
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public HalfEdgeMesh localQuadric200(Fit fit) {
        fit.local.refineLocal(mesh, patch, sharp);
        return mesh;
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public HalfEdgeMesh localLaplacian200() {
        double[] xyz = mesh.positionArray(), out = new double[3 * patch.length];
        for (int i = 0; i < patch.length; i++) {
            laplacian(mesh, xyz, patch[i], out, i);
        }
        for (int i = 0; i < patch.length; i++) {
            mesh.setPosition(patch[i], out[3 * i], out[3 * i + 1], out[3 * i + 2]);
        }
        return mesh;
    }

    /** Moves v half-way to the centroid of its one-ring. */
    private static void laplacian(HalfEdgeMesh m, double[] xyz, int v, double[] out, int at) {
        double cx = 0, cy = 0, cz = 0;
        int n = 0, h0 = m.halfEdge(v), h = h0;
        do {
            int w = 3 * m.target(h);
            cx += xyz[w];
            cy += xyz[w + 1];
            cz += xyz[w + 2];
            n++;
            h = m.rotate(h);
        } while (h != h0);
        out[3 * at] = 0.5 * (xyz[3 * v] + cx / n);
        out[3 * at + 1] = 0.5 * (xyz[3 * v + 1] + cy / n);
        out[3 * at + 2] = 0.5 * (xyz[3 * v + 2] + cz / n);
    }

    /** The first {@code size} vertices a breadth-first walk from {@code seed} reaches: a round patch. */
    static int[] patch(HalfEdgeMesh m, int seed, int size) {
        boolean[] seen = new boolean[m.vertexSlots()];
        int[] out = new int[size];
        int n = 0;
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        queue.add(seed);
        seen[seed] = true;
        while (n < size && !queue.isEmpty()) {
            int v = queue.poll();
            out[n++] = v;
            int h0 = m.halfEdge(v), h = h0;
            do {
                int w = m.target(h);
                if (!seen[w]) {
                    seen[w] = true;
                    queue.add(w);
                }
                h = m.rotate(h);
            } while (h != h0);
        }
        return out;
    }
}
