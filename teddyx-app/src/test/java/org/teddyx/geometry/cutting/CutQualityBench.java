package org.teddyx.geometry.cutting;

import java.util.Locale;
import java.util.Random;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.EditedRegion;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

/**
 * Measures the rounded cuts of CuttingTest's random cases against the figure-quality bounds: per
 * case the whole figure's largest dihedral angle, smallest-angle p5 and edge-length spread, the
 * edited region's ({@link EditedRegion}) dihedral p99 and largest angle, and the volume kept of
 * the sharp cut's. {@code java -cp ... org.teddyx.geometry.cutting.CutQualityBench [cases per blob]}.
 */
final class CutQualityBench {
    private CutQualityBench() {}

    public static void main(String[] args) {
        int perBlob = args.length > 0 ? Integer.parseInt(args[0]) : 1;
        Random random = new Random(11);
        double[] worst = {0, 0, 180, 0, 180, 0, 1};
        int cases = 0, bad = 0;
        for (FigureStrokes.Named blob : FigureStrokes.blobs(5, 8)) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            for (int trial = 0; trial < perBlob; trial++) {
                double[][] stroke = CuttingTest.randomStroke(random, figure.bounds());
                long t0 = System.nanoTime();
                Cut sharp = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT, false);
                long t1 = System.nanoTime();
                Cut rounded = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT);
                long t2 = System.nanoTime();
                MeshQuality q = MeshQuality.of(rounded.mesh()), own = MeshQuality.of(figure);
                EditedRegion r = EditedRegion.of(figure, rounded.mesh());
                boolean formed = MeshChecker.problems(rounded.mesh()).isEmpty();
                bad += formed ? 0 : 1;
                double kept = MeshQuality.volume(rounded.mesh()) / MeshQuality.volume(sharp.mesh());
                System.out.printf(Locale.ROOT,
                        "%-22s own max %5.1f p99 %5.1f | whole max %5.1f p99 %5.1f p5 %4.1f spread %.3f | region max %5.1f p99 %5.1f p5 %4.1f foreign %d | volume %.3f of %.3f %s %4.0f ms (sharp %3.0f)%n",
                        blob.name(), own.dihedralMax(), own.dihedralP99(), q.dihedralMax(), q.dihedralP99(), q.minAngleP5(), q.edgeSpread(), r.dihedralMax(), r.dihedralP99(),
                        r.minAngleP5(), r.foreignKeptFaces(), kept, MeshQuality.volume(sharp.mesh()) / MeshQuality.volume(figure), formed ? "ok" : "BAD", (t2 - t1) / 1e6, (t1 - t0) / 1e6);
                worst[0] = Math.max(worst[0], q.dihedralMax());
                worst[1] = Math.max(worst[1], r.dihedralP99());
                worst[2] = Math.min(worst[2], q.minAngleP5());
                worst[3] = Math.max(worst[3], q.edgeSpread());
                worst[4] = Math.min(worst[4], r.minAngleP5());
                worst[5] = Math.max(worst[5], r.dihedralMax());
                worst[6] = Math.min(worst[6], kept);
                cases++;
            }
        }
        System.out.printf(Locale.ROOT,
                "%d cases, %d not well formed: whole max %.1f, smallest-angle p5 at least %.1f, spread at most %.3f; region max %.1f, p99 %.1f, p5 at least %.1f; volume kept at least %.3f%n",
                cases, bad, worst[0], worst[2], worst[3], worst[5], worst[1], worst[4], worst[6]);
    }
}
