package org.teddyx.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.remesh.RemeshOptions;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.TestFigures;

/**
 * The figure-quality table: every sample, test stroke, corpus polygon and a set of seeded random
 * blobs through the pipeline at default options in both elevation modes, with the quality
 * figures of each figure as inflated and after each extra route given, then the range of each
 * figure per stroke family, and a circle stroke's largest radial error against a sphere.
 * Runs on the test classpath: {@code java -cp ... org.teddyx.bench.FigureQualityBench [SHARED_DIR]}
 * (the shared folder defaults to the system property {@code teddyx.shared}, then {@code ../shared}).
 */
public final class FigureQualityBench {
    /** A way from the inflated figure to the one measured. */
    public record Route(String name, FigureOptions options) {}

    private FigureQualityBench() {}

    public static void main(String[] args) throws Exception {
        Path shared = Path.of(args.length > 0 ? args[0] : System.getProperty("teddyx.shared", "../shared"));
        FigureOptions poisson = FigureOptions.DEFAULT.withInflationKind(InflationKind.POISSON);
        FigureOptions sized = FigureOptions.DEFAULT.withRemesh(RemeshOptions.DEFAULT.withAdaptiveTriangles(RemeshOptions.ADAPTIVE_TRIANGLES));
        run(shared, List.of(new Route("faithful", FigureOptions.DEFAULT.faithful()), new Route("beautified", FigureOptions.DEFAULT),
                new Route("sized", sized), new Route("poisson", poisson.faithful()), new Route("poisson+b", poisson)));
    }

    /** Measures every stroke family on every route and prints the tables. */
    public static void run(Path shared, List<Route> routes) throws Exception {
        List<FigureStrokes.Named> strokes = new ArrayList<>();
        strokes.addAll(FigureStrokes.samples());
        strokes.addAll(FigureStrokes.testStrokes());
        strokes.addAll(FigureStrokes.corpus(shared, 2000));
        strokes.addAll(FigureStrokes.blobs(1, 30));
        Map<String, List<MeshQuality>> byFamily = new LinkedHashMap<>();
        System.out.printf(Locale.ROOT, "%-12s %-34s %-7s %-10s %s%n", "family", "stroke", "mode", "route", MeshQuality.header());
        for (FigureStrokes.Named s : strokes) {
            Stroke polygon;
            try {
                // As the window and the commands prepare a stroke: the default filter, repaired, validated.
                polygon = StrokePreparation.prepare(s.stroke(), -1, true);
            } catch (InvalidStrokeException e) {
                System.out.printf(Locale.ROOT, "%-12s %-34s refused: %s%n", s.family(), s.name(), e.getMessage());
                continue;
            }
            PlanarFigure figure = TeddyPipeline.flat(polygon);
            for (ElevationMode mode : ElevationMode.values()) {
                double volume = MeshQuality.volume(Inflation.inflate(figure, InflationOptions.DEFAULT.withMode(mode)).mesh());
                for (Route r : routes) {
                    TriangleMesh mesh = TeddyPipeline.shape(figure, r.options().withInflation(InflationOptions.DEFAULT.withMode(mode))).mesh();
                    MeshQuality q = MeshQuality.of(mesh);
                    System.out.printf(Locale.ROOT, "%-12s %-34s %-7s %-10s %s%n", s.family(), s.name(), mode.word(), r.name(),
                            q.row(volume));
                    byFamily.computeIfAbsent(r.name() + " | " + s.family() + " | " + mode.word(), k -> new ArrayList<>()).add(q);
                }
            }
        }
        System.out.println();
        System.out.println("| route | family | mode | strokes | smallest angle p5 | dihedral p95 | dihedral p99 | dihedral max | edge spread | triangles | zero-area / inverted / not closed genus 0 |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|");
        for (Map.Entry<String, List<MeshQuality>> e : byFamily.entrySet()) {
            List<MeshQuality> qs = e.getValue();
            int bad = 0, zero = 0, inverted = 0;
            for (MeshQuality q : qs) {
                zero += q.zeroAreaFaces();
                inverted += q.invertedFaces();
                bad += q.closed() && q.manifold() && q.genus() == 0 ? 0 : 1;
            }
            System.out.printf(Locale.ROOT, "| %s | %d | %s | %s | %s | %s | %s | %s | %d / %d / %d |%n", e.getKey(), qs.size(),
                    range(qs, MeshQuality::minAngleP5, "%.1f"), range(qs, MeshQuality::dihedralP95, "%.1f"),
                    range(qs, MeshQuality::dihedralP99, "%.1f"), range(qs, MeshQuality::dihedralMax, "%.1f"),
                    range(qs, MeshQuality::edgeSpread, "%.2f"), range(qs, q -> q.triangles(), "%.0f"), zero, inverted, bad);
        }
        System.out.println();
        PlanarFigure circle = TestPolygons.flatFigure(FigureStrokes.circle(120, 100));
        for (ElevationMode mode : ElevationMode.values()) {
            for (Route r : routes) {
                TriangleMesh mesh = TeddyPipeline.shape(circle, r.options().withInflation(InflationOptions.DEFAULT.withMode(mode))).mesh();
                System.out.printf(Locale.ROOT, "circle stroke, %s mode, %s: largest radial error %.2f %%%n", mode.word(), r.name(),
                        100 * TestFigures.radialError(mesh, 100));
            }
        }
    }

    private static String range(List<MeshQuality> qs, java.util.function.ToDoubleFunction<MeshQuality> f, String number) {
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (MeshQuality q : qs) {
            lo = Math.min(lo, f.applyAsDouble(q));
            hi = Math.max(hi, f.applyAsDouble(q));
        }
        return String.format(Locale.ROOT, number + " - " + number, lo, hi);
    }
}
