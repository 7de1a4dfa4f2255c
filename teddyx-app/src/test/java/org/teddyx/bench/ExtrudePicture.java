package org.teddyx.bench;

import java.nio.file.Path;
import org.teddyx.geometry.extrusion.Extrusion;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.ExportPlacement;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.Samples;

/**
 * The picture of docs/extrusion.md: the teddy bear, then with a snout pulled out of its front,
 * then with a tail curling out of its back too, flat-shaded and turned so that the new parts
 * show. The strokes are the ones docs/extrusion.md lists. Runs on the test classpath:
 * {@code java -cp ... org.teddyx.bench.ExtrudePicture docs/images/extrusion.png}.
 */
public final class ExtrudePicture {
    private ExtrudePicture() {}

    public static void main(String[] args) throws Exception {
        // As ./teddyx inflate writes it: centred, the sketch's up as +y, facing +z, so the strokes are the docs' own.
        TriangleMesh teddy = ExportPlacement.place(TeddyPipeline.build(Samples.stroke("teddy"), -1, true, FigureOptions.DEFAULT).mesh(),
                Double.NaN, true);
        double[][] snout = snout(), tail = tail();
        TriangleMesh withSnout = Extrusion.extrude(teddy, circle(0, 115, 22)[0], circle(0, 115, 22)[1], snout[0], snout[1], false).mesh();
        TriangleMesh withTail = Extrusion.extrude(withSnout, circle(0, -70, 28)[0], circle(0, -70, 28)[1], tail[0], tail[1], true).mesh();
        TriangleMesh[] meshes = {teddy, withSnout, withTail};
        String[] names = {"the teddy bear", "a snout pulled out of its front", "and a tail out of its back"};
        double[][] turns = {{0, -30}, {70, -15}, {-120, -20}};
        PictureRow.write(meshes, names, turns, PictureRow::largestDihedral, Path.of(args[0]));
    }

    /** A circle of 32 points. */
    static double[][] circle(double cx, double cy, double r) {
        double[][] out = new double[2][32];
        for (int i = 0; i < 32; i++) {
            out[0][i] = cx + r * Math.cos(2 * Math.PI * i / 32);
            out[1][i] = cy + r * Math.sin(2 * Math.PI * i / 32);
        }
        return out;
    }

    /** The snout seen from the side: out of the base's ends, (-22, 115) and (22, 115), 50 units to a round tip. */
    static double[][] snout() {
        return arm(0, 115, 22, -50, 0.3, 0);
    }

    /** The tail seen from the side: 110 units out of the back, tapering and bending 50 units aside. */
    static double[][] tail() {
        return arm(0, -70, 28, -110, 0.4, 50);
    }

    /**
     * An arm drawn along y ({@code length} units, down for a negative one) from the base's ends
     * (cx - half, cy) and (cx + half, cy): its sides
     * taper by {@code taper} and bend {@code lean} aside (as t squared), rounded at the tip.
     */
    static double[][] arm(double cx, double cy, double half, double length, double taper, double lean) {
        int k = 12;
        double[][] out = new double[2][2 * k + 1];
        for (int i = 0; i <= k; i++) {
            double t = (double) i / k, hw = half * (1 - taper * t) * Math.sqrt(Math.max(0, 1 - Math.pow(t, 6)));
            double ax = cx + lean * t * t, ay = cy + length * t;
            out[0][i] = ax - hw;
            out[1][i] = ay;
            out[0][2 * k - i] = ax + hw;
            out[1][2 * k - i] = ay;
        }
        return out;
    }
}
