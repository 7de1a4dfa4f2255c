package org.teddyx.bench;

import java.util.List;
import java.util.concurrent.TimeUnit;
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
import org.teddyx.geometry.inflation.Elevation;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.MeshConstruction;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.inflation.TestFigures;
import org.teddyx.geometry.smoothing.AxisCurve;
import org.teddyx.geometry.smoothing.BSplineSmoothing;
import org.teddyx.mesh.TriangleMesh;

/**
 * The 3D stages of the pipeline, one by one and together, on a sleeve of about as many boundary
 * points as a stroke of {@code points} points, with the default options (roundness 4, three
 * rounds of B-spline smoothing). The peer is {@link TriangleMesh#vertexNormals()} of the result,
 * the cheapest full pass over the mesh, which every consumer of the figure does anyway.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class InflationBenchmark {
    @Param({"300", "3000"})
    int points;

    PlanarFigure figure;
    double[] spine;
    List<AxisCurve> curves;
    TriangleMesh mesh;

    @Setup
    public void setup() {
        figure = TestFigures.sleeveOfAbout(points);
        InflationOptions o = InflationOptions.DEFAULT;
        spine = Inflation.raise(figure, o);
        curves = Inflation.curves(figure);
        mesh = Inflation.inflate(figure, o).mesh();
    }

    @Benchmark
    public double[] elevation() {
        return Elevation.heights(figure, InflationOptions.DEFAULT.mode(), 1);
    }

    @Benchmark
    public List<AxisCurve> axisCurves() {
        return Inflation.curves(figure);
    }

    @Benchmark
    public double[] bsplineSmoothing() {
        return BSplineSmoothing.smooth(curves, spine, InflationOptions.DEFAULT.iterations());
    }

    @Benchmark
    public TriangleMesh meshConstruction() {
        return MeshConstruction.build(figure, spine, InflationOptions.DEFAULT.roundness());
    }

    @Benchmark
    public InflatedFigure inflateAll() {
        return Inflation.inflate(figure, InflationOptions.DEFAULT);
    }

    @Benchmark
    public double[] peerVertexNormals() {
        return mesh.vertexNormals();
    }
}
