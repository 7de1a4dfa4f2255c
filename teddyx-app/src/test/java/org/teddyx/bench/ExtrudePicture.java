package org.teddyx.bench;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.teddyx.figures.MeshDrawing;
import org.teddyx.geometry.extrusion.Extrusion;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.ExportPlacement;
import org.teddyx.mesh.MeshQuality;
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
        // As ./teddyx inflate writes it: centred, the sketch's up as +y, so the strokes are the docs' own.
        TriangleMesh teddy = ExportPlacement.place(TeddyPipeline.build(Samples.stroke("teddy"), -1, true, FigureOptions.DEFAULT).mesh(),
                Double.NaN, true);
        double[][] snout = snout(), tail = tail();
        TriangleMesh withSnout = Extrusion.extrude(teddy, circle(0, -115, 22)[0], circle(0, -115, 22)[1], snout[0], snout[1], false).mesh();
        TriangleMesh withTail = Extrusion.extrude(withSnout, circle(0, 70, 28)[0], circle(0, 70, 28)[1], tail[0], tail[1], true).mesh();
        TriangleMesh[] meshes = {teddy, withSnout, withTail};
        String[] names = {"the teddy bear", "a snout pulled out of its front", "and a tail out of its back"};
        double[][] turns = {{0, -30}, {-70, -15}, {120, -20}};
        int w = 420, h = 380, label = 36;
        BufferedImage grid = new BufferedImage(3 * w, h + label, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = grid.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, grid.getWidth(), grid.getHeight());
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        for (int i = 0; i < meshes.length; i++) {
            MeshQuality q = MeshQuality.of(meshes[i]);
            g.drawImage(MeshDrawing.draw(sketchFrame(meshes[i]), w, h, rotation(turns[i][0], turns[i][1]), false), i * w, label, null);
            g.setColor(Color.BLACK);
            g.drawString(names[i], i * w + 8, 14);
            g.drawString(String.format(Locale.ROOT, "%d faces, %s; dihedral max %.0f deg", q.triangles(),
                    q.closed() && q.manifold() ? "closed manifold, genus " + q.genus() : "OPEN", q.dihedralMax()), i * w + 8, 30);
        }
        ImageIO.write(grid, "png", Path.of(args[0]).toFile());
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

    /** The snout seen from the side: out of the base's ends, (-22, -115) and (22, -115), 50 units to a round tip. */
    static double[][] snout() {
        return arm(0, -115, 22, 50, 0.3, 0);
    }

    /** The tail seen from the side: 110 units out of the back, tapering and bending 50 units aside. */
    static double[][] tail() {
        return arm(0, 70, 28, 110, 0.4, 50);
    }

    /**
     * An arm drawn up (+y) from the base's ends (cx - half, cy) and (cx + half, cy): its sides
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

    /** The figure turned back into the sketch's frame (y down), the one the drawing shows upright. */
    private static TriangleMesh sketchFrame(TriangleMesh m) {
        double[] p = m.positions();
        for (int i = 0; i < p.length; i += 3) {
            p[i + 1] = -p[i + 1];
            p[i + 2] = -p[i + 2];
        }
        return m.withPositions(p);
    }

    /** A turn about the vertical axis, then a tilt about the horizontal one (degrees). */
    private static double[] rotation(double about, double tilt) {
        double ca = Math.cos(Math.toRadians(about)), sa = Math.sin(Math.toRadians(about));
        double ct = Math.cos(Math.toRadians(tilt)), st = Math.sin(Math.toRadians(tilt));
        return new double[] {ca, 0, sa, st * sa, ct, -st * ca, -ct * sa, st, ct * ca};
    }
}
