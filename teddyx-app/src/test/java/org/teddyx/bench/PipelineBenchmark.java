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
import org.teddyx.geometry.chordal.ChordalTriangulation;
import org.teddyx.geometry.chordal.Pruning;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.PenBlobs;

/**
 * A drawn stroke of {@code points} points to the final smoothed mesh (default options, no
 * refinement), stage by stage and whole, beside JTS's constrained Delaunay triangulation of the
 * same polygon as the peer. The stroke is a wobbly blob as a pen draws it: raw points twice as
 * dense as the filter keeps, so the preparation stage does real work.
 * {@code ./teddyx bench jmh PipelineBenchmark}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class PipelineBenchmark {
    /** Points left after filtering (the raw stroke has about twice as many). */
    @Param({"300", "3000"})
    int points;

    Stroke raw;
    double minDistance;
    Stroke polygon;
    Triangulation cdt;
    ChordalTriangulation pruned;
    PlanarFigure flat;
    Polygon jtsPolygon;

    @Setup
    public void setup() {
        int n = 2 * points;
        raw = penBlob(n, new Random(7));
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = raw.x(i);
            y[i] = raw.y(i);
        }
        // Half the raw spacing, so that the filter keeps about every other point.
        double perimeter = 0;
        for (int i = 0; i < n; i++) {
            perimeter += Math.hypot(x[(i + 1) % n] - x[i], y[(i + 1) % n] - y[i]);
        }
        minDistance = 1.5 * perimeter / n;
        polygon = StrokePreparation.prepare(raw, minDistance, true);
        cdt = Triangulator.triangulateValid(polygon, TriangulationMethod.EXACT);
        pruned = Pruning.of(cdt).triangulation();
        flat = FlatFigures.of(pruned);
        Coordinate[] ring = new Coordinate[polygon.size() + 1];
        for (int i = 0; i < polygon.size(); i++) {
            ring[i] = new Coordinate(polygon.x(i), polygon.y(i));
        }
        ring[polygon.size()] = ring[0].copy();
        jtsPolygon = new GeometryFactory().createPolygon(ring);
    }

    /** A wobbly blob of {@code n} points as a pen draws it ({@link PenBlobs}). */
    static Stroke penBlob(int n, Random rnd) {
        return PenBlobs.of(n, rnd);
    }

    @Benchmark
    public Stroke stage1Prepare() {
        return StrokePreparation.prepare(raw, minDistance, true);
    }

    @Benchmark
    public Triangulation stage2Cdt() {
        return Triangulator.triangulateValid(polygon, TriangulationMethod.EXACT);
    }

    @Benchmark
    public ChordalTriangulation stage3PruneAndFan() {
        return Pruning.of(cdt).triangulation();
    }

    @Benchmark
    public TriangleMesh stage4InflateAndSmooth() {
        return Inflation.inflate(flat, InflationOptions.DEFAULT).mesh();
    }

    @Benchmark
    public TriangleMesh wholePipeline() {
        Stroke p = StrokePreparation.prepare(raw, minDistance, true);
        ChordalTriangulation t = Pruning.of(Triangulator.triangulateValid(p, TriangulationMethod.EXACT)).triangulation();
        return Inflation.inflate(FlatFigures.of(t), InflationOptions.DEFAULT).mesh();
    }

    @Benchmark
    public Geometry peerJtsCdt() {
        return ConstrainedDelaunayTriangulator.triangulate(jtsPolygon);
    }
}
