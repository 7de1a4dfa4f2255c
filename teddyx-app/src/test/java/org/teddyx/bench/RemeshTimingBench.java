package org.teddyx.bench;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;
import org.teddyx.geometry.inflation.FlatFigures;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.remesh.IsotropicRemesher;
import org.teddyx.geometry.remesh.RemeshOptions;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.TriangleMesh;

/**
 * Time from stroke to figure on generated wobbly blobs of 300 and 3,000 points: the thesis route
 * (2D pipeline, inflation, B-splines) and the remeshing after it, median and p90 of a few runs
 * after warming up. Runs on the test classpath: {@code java -cp ... org.teddyx.bench.RemeshTimingBench [RUNS]}.
 */
public final class RemeshTimingBench {
    private RemeshTimingBench() {}

    public static void main(String[] args) {
        int runs = args.length > 0 ? Integer.parseInt(args[0]) : 9;
        for (int points : new int[] {300, 3000}) {
            Stroke stroke = PipelineBenchmark.penBlob(points, new Random(7));
            double[] thesis = new double[runs], remesh = new double[runs];
            int triangles = 0;
            for (int r = -2; r < runs; r++) {
                long t0 = System.nanoTime();
                PlanarFigure figure = FlatFigures.of(stroke, TriangulationMethod.EXACT, true);
                TriangleMesh inflated = Inflation.inflate(figure, InflationOptions.DEFAULT).mesh();
                long t1 = System.nanoTime();
                TriangleMesh out = IsotropicRemesher.remesh(inflated, RemeshOptions.DEFAULT);
                long t2 = System.nanoTime();
                triangles = out.triangleCount();
                if (r >= 0) {
                    thesis[r] = (t1 - t0) / 1e6;
                    remesh[r] = (t2 - t1) / 1e6;
                }
            }
            print("thesis route", points, thesis, "");
            print("remeshing after it", points, remesh, " (" + triangles + " triangles)");
        }
    }

    private static void print(String what, int points, double[] ms, String tail) {
        double[] s = ms.clone();
        Arrays.sort(s);
        System.out.printf(Locale.ROOT, "%s %d points: median %.1f ms, p90 %.1f ms%s%n", what, points, s[s.length / 2],
                s[(int) Math.ceil(0.9 * s.length) - 1], tail);
    }

}
