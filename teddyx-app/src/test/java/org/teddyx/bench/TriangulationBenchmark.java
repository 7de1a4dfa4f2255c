package org.teddyx.bench;

import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;

/**
 * The exact CDT of a polygon against JTS's ConstrainedDelaunayTriangulator on the same polygons,
 * in one run: a noisy blob (pen jitter of half the point spacing on a smooth blob with two
 * concave lobes) and a near-circle (radius noise 1e-7), 1k, 10k and 100k points, as bench cdt generates them. {@code exact} includes validating
 * the stroke (the sweep); {@code exactValidated} is the triangulation alone. Run with
 * {@code ./teddyx bench jmh TriangulationBenchmark}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgs = {"-Xmx2g"})
public class TriangulationBenchmark {
    @Param({"1000", "10000", "100000"})
    int points;

    @Param({"blob", "circle"})
    String shape;

    Stroke stroke;
    Stroke validated;
    Polygon jtsPolygon;

    @Setup
    public void setup() {
        // The same polygons as bench cdt measures beside Triangle.
        double[][] xy = CdtBench.polygon(shape.equals("blob") ? "blob" : "near-circle", points, new Random(2024 + points));
        double[] x = xy[0], y = xy[1];
        stroke = Stroke.of(x, y, null);
        validated = StrokeValidator.validate(stroke);
        Coordinate[] ring = new Coordinate[points + 1];
        for (int i = 0; i < points; i++) {
            ring[i] = new Coordinate(x[i], y[i]);
        }
        ring[points] = ring[0].copy();
        jtsPolygon = new GeometryFactory().createPolygon(ring);
    }

    @Benchmark
    public Triangulation exact() {
        return Triangulator.triangulate(stroke, TriangulationMethod.EXACT);
    }

    @Benchmark
    public Triangulation exactValidated() {
        return Triangulator.triangulateValid(validated, TriangulationMethod.EXACT);
    }

    @Benchmark
    public Geometry jts() {
        return ConstrainedDelaunayTriangulator.triangulate(jtsPolygon);
    }
}
