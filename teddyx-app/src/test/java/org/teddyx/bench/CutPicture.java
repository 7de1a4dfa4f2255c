package org.teddyx.bench;

import java.nio.file.Path;
import org.teddyx.geometry.cutting.Cut;
import org.teddyx.geometry.cutting.CutSide;
import org.teddyx.geometry.cutting.Cutting;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.Samples;

/**
 * The picture of docs/cutting.md: the teddy bear, then cut down its middle with the right half
 * kept, then cut across both legs with the body kept, flat-shaded and turned so that the cut faces
 * show. Runs on the test classpath: {@code java -cp ... org.teddyx.bench.CutPicture docs/images/cutting.png}.
 */
public final class CutPicture {
    private CutPicture() {}

    public static void main(String[] args) throws Exception {
        TriangleMesh teddy = TeddyPipeline.build(Samples.stroke("teddy"), -1, true, FigureOptions.DEFAULT).mesh();
        double[] b = teddy.bounds();
        double midX = 0.5 * (b[0] + b[3]), legs = b[1] + 0.22 * (b[4] - b[1]);
        Cut middle = Cutting.cut(teddy, new double[] {midX, midX + 10}, new double[] {b[1], b[4]}, CutSide.RIGHT);
        Cut legless = Cutting.cut(teddy, new double[] {b[0], midX, b[3]}, new double[] {legs, legs + 15, legs}, CutSide.LEFT);
        TriangleMesh[] meshes = {teddy, middle.mesh(), legless.mesh()};
        String[] names = {"the teddy bear", "cut down the middle, the right kept", "cut across the legs, the body kept"};
        double[][] turns = {{0, -30}, {-55, -20}, {20, 50}};
        PictureRow.write(meshes, names, turns, PictureRow::smallestAngle, Path.of(args[0]));
    }

}
