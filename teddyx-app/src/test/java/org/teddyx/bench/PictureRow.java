package org.teddyx.bench;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.Function;
import javax.imageio.ImageIO;
import org.teddyx.figures.MeshDrawing;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;

/**
 * The docs' pictures of Teddy's operations: figures side by side, flat-shaded (so that no facet
 * hides), each turned its own way, named and captioned with its quality figures.
 */
final class PictureRow {
    private static final int WIDTH = 420, HEIGHT = 380, LABEL = 36;

    private PictureRow() {}

    /** A caption of counts, closedness and the smallest angle. */
    static String smallestAngle(MeshQuality q) {
        return String.format(Locale.ROOT, "%d faces, %s; min angle p5 %.0f deg", q.triangles(), closedness(q), q.minAngleP5());
    }

    /** A caption of counts, closedness and the largest dihedral angle. */
    static String largestDihedral(MeshQuality q) {
        return String.format(Locale.ROOT, "%d faces, %s; dihedral max %.0f deg", q.triangles(), closedness(q), q.dihedralMax());
    }

    private static String closedness(MeshQuality q) {
        return q.closed() && q.manifold() ? "closed manifold, genus " + q.genus() : "OPEN";
    }

    /** Draws {@code meshes} in a row, {@code turns[i]} = {about the vertical, tilt} in degrees, to {@code out}. */
    static void write(TriangleMesh[] meshes, String[] names, double[][] turns, Function<MeshQuality, String> caption, Path out)
            throws IOException {
        BufferedImage grid = new BufferedImage(meshes.length * WIDTH, HEIGHT + LABEL, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = grid.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, grid.getWidth(), grid.getHeight());
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        for (int i = 0; i < meshes.length; i++) {
            g.drawImage(MeshDrawing.draw(meshes[i], WIDTH, HEIGHT, rotation(turns[i][0], turns[i][1]), false), i * WIDTH, LABEL, null);
            g.setColor(Color.BLACK);
            g.drawString(names[i], i * WIDTH + 8, 14);
            g.drawString(caption.apply(MeshQuality.of(meshes[i])), i * WIDTH + 8, 30);
        }
        ImageIO.write(grid, "png", out.toFile());
    }

    /** A turn about the vertical axis, then a tilt about the horizontal one (degrees), row-major. */
    static double[] rotation(double about, double tilt) {
        double ca = Math.cos(Math.toRadians(about)), sa = Math.sin(Math.toRadians(about));
        double ct = Math.cos(Math.toRadians(tilt)), st = Math.sin(Math.toRadians(tilt));
        // tilt (about x) times turn (about y)
        return new double[] {ca, 0, sa, st * sa, ct, -st * ca, -ct * sa, st, ct * ca};
    }
}
