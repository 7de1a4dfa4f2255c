package org.teddyx.bench;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Random;
import javax.imageio.ImageIO;
import org.teddyx.figures.MeshDrawing;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.pipeline.Figure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.samples.PenBlobs;
import org.teddyx.samples.Samples;

/**
 * The picture of docs/inflation.md: the teddy bear, a pen blob and the corpus's bird, each on the
 * faithful route above the beautified one (the thesis's mode raised from the medial radius,
 * lowered to the thesis's measure), then Teddy's elevation mode beautified (the disc inflation)
 * and the beautified Poisson inflation below, flat-shaded (smooth shading hides facets), with their
 * quality figures. Runs on the test classpath:
 * {@code java -cp ... org.teddyx.bench.FigureRoutesPicture OUT.png [SHARED_DIR]}.
 */
public final class FigureRoutesPicture {
    private static final int ROWS = 4;

    private FigureRoutesPicture() {}

    public static void main(String[] args) throws Exception {
        Path shared = Path.of(args.length > 1 ? args[1] : "../shared");
        Stroke[] strokes = {Samples.stroke("teddy"), PenBlobs.of(300, new Random(3)),
            StrokeFiles.read(shared.resolve("corpus/polygons/bird.dat"))};
        String[] names = {"teddy (sample)", "pen blob, 300 points", "bird.dat (corpus)"};
        int w = 420, h = 360, label = 36;
        BufferedImage grid = new BufferedImage(3 * w, ROWS * (h + label), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = grid.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, grid.getWidth(), grid.getHeight());
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        // Seen from the front and a little above, as the window first shows a figure tilted.
        double c = Math.cos(Math.toRadians(-35)), s = Math.sin(Math.toRadians(-35));
        double[] rotation = {1, 0, 0, 0, c, s, 0, -s, c};
        for (int i = 0; i < strokes.length; i++) {
            for (int row = 0; row < ROWS; row++) {
                FigureOptions options = row == 0 ? FigureOptions.DEFAULT.faithful()
                        : row == 1 ? FigureOptions.DEFAULT
                        : row == 2 ? FigureOptions.DEFAULT.withInflation(InflationOptions.DEFAULT.withMode(ElevationMode.TEDDY))
                        : FigureOptions.DEFAULT.withInflationKind(InflationKind.POISSON);
                Figure figure = TeddyPipeline.build(strokes[i], -1, true, options);
                MeshQuality q = MeshQuality.of(figure.mesh());
                int top = row * (h + label);
                g.drawImage(MeshDrawing.draw(figure.mesh(), w, h, rotation, false), i * w, top + label, null);
                g.setColor(Color.BLACK);
                g.drawString(names[i] + ", " + options.inflationKind().word()
                        + (row == 1 ? " (thesis mode: lowered disc)" : row == 2 ? " (teddy mode: disc)" : "") + ", "
                        + options.route().word(), i * w + 8, top + 14);
                g.drawString(String.format(Locale.ROOT, "dihedral p99 %.0f, max %.0f; min angle p5 %.0f deg; %d faces",
                        q.dihedralP99(), q.dihedralMax(), q.minAngleP5(), q.triangles()), i * w + 8, top + 30);
            }
        }
        ImageIO.write(grid, "png", Path.of(args[0]).toFile());
    }
}
