package org.teddyx.bench;

import java.nio.file.Path;
import org.teddyx.geometry.extrusion.Digging;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.ExportPlacement;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.Samples;

/**
 * The picture of docs/extrusion.md's digging: the teddy bear, then with two eye sockets dug into
 * its face, then with a deep navel dug into its belly too, flat-shaded and turned so that the
 * cavities show. The strokes are the ones docs/extrusion.md lists. Runs on the test classpath:
 * {@code java -cp ... org.teddyx.bench.DigPicture docs/images/digging.png}.
 */
public final class DigPicture {
    private DigPicture() {}

    public static void main(String[] args) throws Exception {
        TriangleMesh teddy = ExportPlacement.place(TeddyPipeline.build(Samples.stroke("teddy"), -1, true, FigureOptions.DEFAULT).mesh(),
                Double.NaN, true);
        TriangleMesh eyes = teddy;
        for (double x : new double[] {-45, 45}) {
            double[][] base = ExtrudePicture.circle(x, EYE_Y, 18), socket = ExtrudePicture.arm(x, EYE_Y, 18, -30, 0, 0);
            eyes = Digging.dig(eyes, base[0], base[1], socket[0], socket[1], false).mesh();
        }
        double[][] base = ExtrudePicture.circle(0, -40, 22), navel = ExtrudePicture.arm(0, -40, 22, -80, 0.3, 0);
        TriangleMesh withNavel = Digging.dig(eyes, base[0], base[1], navel[0], navel[1], false).mesh();
        TriangleMesh[] meshes = {teddy, eyes, withNavel};
        String[] names = {"the teddy bear", "two eye sockets dug into its face", "and a navel 80 deep"};
        double[][] turns = {{0, -30}, {0, -10}, {30, 10}};
        PictureRow.write(meshes, names, turns, PictureRow::largestDihedral, Path.of(args[0]));
    }

    /** The eyes' height in the figure file's frame. */
    static final double EYE_Y = 130;
}
