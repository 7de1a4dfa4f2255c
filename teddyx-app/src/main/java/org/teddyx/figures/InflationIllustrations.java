package org.teddyx.figures;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.teddyx.geometry.inflation.HumpsTable;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.Inflation;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.OffscreenRenderer;

/**
 * The thesis's Illustrations 19-26 (Section II) from flat figures: the mesh construction, the
 * humps growing with the elevation factor, and the Igarashi and bean examples before and after
 * B-spline smoothing, each picture labelled with the numbers that go with it. 3D views are
 * rendered with OpenGL offscreen when a display is there (Xvfb will do), in software otherwise.
 */
public final class InflationIllustrations {
    /** The elevation factor of the before / after pictures: high enough for the humps to show. */
    static final double BEFORE_AFTER_FACTOR = 2;
    private static final int W = 640;
    private static final int H = 480;

    private InflationIllustrations() {}

    /** The flat figures the illustrations are made from. */
    public record Inputs(PlanarFigure construction, PlanarFigure elongated, PlanarFigure igarashi, PlanarFigure bean) {}

    /** Writes the PNGs (and {@code illustration-20-humps.txt}, the numbers) into {@code dir}; returns the files. */
    public static List<Path> write(Inputs in, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<Path> files = new ArrayList<>();
        InflationOptions base = InflationOptions.DEFAULT;

        TriangleMesh construction = Inflation.inflate(in.construction(), base.withRoundness(3).withSmoothing(Smoothing.NONE)).mesh();
        BufferedImage flat = FlatFigureDrawing.draw(in.construction(), W / 2, H);
        BufferedImage wire = MeshDrawing.draw(construction, W, H, tilted(-55), true);
        files.add(save(sideBySide(List.of(flat, wire), List.of("final triangulation", "arcs over each chordal-boundary edge, stitched (roundness 3)")),
                dir, "illustration-19-mesh-construction.png"));

        List<BufferedImage> humps = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        for (int factor = 1; factor <= 4; factor++) {
            InflatedFigure f = Inflation.inflate(in.elongated(), base.withElevation(factor).withSmoothing(Smoothing.NONE));
            humps.add(view(f.mesh(), W / 2, H / 2));
            labels.add(String.format(Locale.ROOT, "factor %d: roughness %.3f", factor, f.roughness()));
        }
        files.add(save(grid(humps, labels, 2), dir, "illustration-20-humps.png"));
        Path table = dir.resolve("illustration-20-humps.txt");
        String numbers = "# roughness of the chordal heights along the axis (see docs/inflation.md)\n"
                + HumpsTable.format(HumpsTable.of(in.elongated(), base));
        AtomicFile.write(table, out -> out.write(numbers.getBytes(StandardCharsets.UTF_8)));
        files.add(table);

        files.addAll(beforeAfter(in.igarashi(), dir, 21, "igarashi"));
        files.addAll(beforeAfter(in.bean(), dir, 24, "bean"));
        return files;
    }

    private static List<Path> beforeAfter(PlanarFigure figure, Path dir, int first, String name) throws IOException {
        InflationOptions options = InflationOptions.DEFAULT.withElevation(BEFORE_AFTER_FACTOR);
        InflatedFigure before = Inflation.inflate(figure, options.withSmoothing(Smoothing.NONE));
        InflatedFigure after = Inflation.inflate(figure, options);
        List<Path> files = new ArrayList<>();
        files.add(save(label(FlatFigureDrawing.draw(figure, W, H), name + " triangulation"), dir,
                String.format(Locale.ROOT, "illustration-%d-%s-triangulation.png", first, name)));
        files.add(save(label(view(before.mesh(), W, H), String.format(Locale.ROOT, "before B-spline smoothing (factor %.0f): roughness %.3f",
                BEFORE_AFTER_FACTOR, before.roughness())), dir, String.format(Locale.ROOT, "illustration-%d-%s-before-smoothing.png", first + 1, name)));
        files.add(save(label(view(after.mesh(), W, H), String.format(Locale.ROOT, "after B-spline smoothing (%d rounds): roughness %.3f",
                options.iterations(), after.roughness())), dir, String.format(Locale.ROOT, "illustration-%d-%s-after-smoothing.png", first + 2, name)));
        return files;
    }

    /** A low oblique view from the front: the figure's top towards the top of the picture. */
    static double[] tilted(double degrees) {
        double a = Math.toRadians(degrees);
        return new double[] {1, 0, 0, 0, Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a)};
    }

    /** The shaded figure, by OpenGL when it can be had here, else drawn in software. */
    static BufferedImage view(TriangleMesh mesh, int width, int height) {
        double[] rotation = tilted(-60);
        String display = System.getenv("DISPLAY");
        if (display != null && !display.isEmpty() && OffscreenRenderer.available()) {
            try {
                return OffscreenRenderer.render(mesh, width, height, rotation).toImage();
            } catch (RuntimeException e) {
                // No usable GL context after all (no display): fall through to software.
            }
        }
        return MeshDrawing.draw(mesh, width, height, rotation, false);
    }

    private static BufferedImage label(BufferedImage image, String text) {
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
            g.setColor(Color.DARK_GRAY);
            g.drawString(text, 10, 20);
        } finally {
            g.dispose();
        }
        return image;
    }

    private static BufferedImage sideBySide(List<BufferedImage> images, List<String> labels) {
        int width = 0, height = 0;
        for (BufferedImage i : images) {
            width += i.getWidth();
            height = Math.max(height, i.getHeight());
        }
        BufferedImage out = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        try {
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            int x = 0;
            for (int k = 0; k < images.size(); k++) {
                g.drawImage(label(images.get(k), labels.get(k)), x, 0, null);
                x += images.get(k).getWidth();
            }
        } finally {
            g.dispose();
        }
        return out;
    }

    private static BufferedImage grid(List<BufferedImage> images, List<String> labels, int columns) {
        int w = images.get(0).getWidth(), h = images.get(0).getHeight();
        int rows = (images.size() + columns - 1) / columns;
        BufferedImage out = new BufferedImage(columns * w, rows * h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        try {
            for (int k = 0; k < images.size(); k++) {
                g.drawImage(label(images.get(k), labels.get(k)), (k % columns) * w, (k / columns) * h, null);
            }
        } finally {
            g.dispose();
        }
        return out;
    }

    private static Path save(BufferedImage image, Path dir, String name) throws IOException {
        Path file = dir.resolve(name);
        AtomicFile.write(file, out -> {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
        return file;
    }
}
