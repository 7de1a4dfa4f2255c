package org.teddyx.bench;

import java.nio.file.Path;
import org.teddyx.geometry.joining.JoinDepth;
import org.teddyx.geometry.joining.Joining;
import org.teddyx.geometry.joining.NewPart;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.Samples;

/**
 * The picture of docs/joining.md: the teddy bear with a round belly added in front, a tail added
 * behind, and a long bar pushed through its body, flat-shaded and turned so that the seams show.
 * Runs on the test classpath: {@code java -cp ... org.teddyx.bench.JoinPicture docs/images/joining.png}.
 */
public final class JoinPicture {
    private JoinPicture() {}

    public static void main(String[] args) throws Exception {
        TriangleMesh teddy = TeddyPipeline.build(Samples.stroke("teddy"), -1, true, FigureOptions.DEFAULT).mesh();
        double[] b = teddy.bounds();
        double w = b[3] - b[0], h = b[4] - b[1], cx = 0.5 * (b[0] + b[3]);
        double blend = Joining.defaultBlend(teddy);
        TriangleMesh belly = Joining.join(teddy, NewPart.of(ellipse(cx, b[1] + 0.38 * h, 0.16 * w, 0.13 * h), -1), JoinDepth.FRONT, blend).mesh();
        TriangleMesh tail = Joining.join(teddy, NewPart.of(ellipse(cx + 0.12 * w, b[1] + 0.25 * h, 0.1 * w, 0.08 * h), -1), JoinDepth.BACK, blend).mesh();
        TriangleMesh bar = Joining.join(teddy, NewPart.of(ellipse(cx, b[1] + 0.45 * h, 0.7 * w, 0.05 * h), -1), JoinDepth.THROUGH, blend).mesh();
        TriangleMesh[] meshes = {belly, tail, bar};
        String[] names = {"a belly added in front", "a tail added behind", "a bar through the body"};
        double[][] turns = {{-60, -15}, {150, -15}, {-35, -25}};
        PictureRow.write(meshes, names, turns, PictureRow::smallestAngle, Path.of(args[0]));
    }

    /** A closed stroke of 64 points round an ellipse in the figure's frame. */
    private static Stroke ellipse(double cx, double cy, double rx, double ry) {
        int n = 64;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x[i] = cx + rx * Math.cos(a);
            y[i] = cy + ry * Math.sin(a);
        }
        return Stroke.of(x, y, null);
    }

}
