package org.teddyx.figures;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.chordal.AxisEdge;
import org.teddyx.geometry.chordal.ChordalAxis;
import org.teddyx.geometry.chordal.ChordalTriangulation;
import org.teddyx.geometry.chordal.Pruning;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.io.AtomicFile;

/**
 * Pictures of each stage of the 2D pipeline as the thesis's Illustrations 1-18 show them, drawn
 * with Java2D in software (no display or GL needed): the stroke, its convex split, the
 * approximate and the exact CDT, the initial chordal axis, the pruning (terminal polygons and
 * fans) and the final triangulation. Drawn in the stroke's own y-down coordinates.
 */
public final class StageFigures {
    private static final int SIZE = 720;
    private static final int MARGIN = 40;
    private static final Color INK = new Color(30, 30, 30);
    private static final Color FAINT = new Color(150, 150, 160);
    private static final Color AXIS = new Color(200, 40, 40);
    private static final Color SPLIT = new Color(30, 90, 200);
    private static final Color FILL = new Color(240, 236, 225);

    private final Stroke polygon;
    private final Triangulator.Stages stages;
    private final ChordalAxis initialAxis;
    private final Pruning.Result pruning;
    private final double scale, offsetX, offsetY;

    private StageFigures(Stroke polygon) {
        this.polygon = polygon;
        this.stages = Triangulator.stages(polygon);
        this.initialAxis = ChordalAxis.of(stages.flipped());
        this.pruning = Pruning.of(stages.flipped());
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < polygon.size(); i++) {
            minX = Math.min(minX, polygon.x(i));
            maxX = Math.max(maxX, polygon.x(i));
            minY = Math.min(minY, polygon.y(i));
            maxY = Math.max(maxY, polygon.y(i));
        }
        double span = Math.max(maxX - minX, maxY - minY);
        scale = (SIZE - 2 * MARGIN) / (span > 0 ? span : 1);
        offsetX = MARGIN + ((SIZE - 2 * MARGIN) - scale * (maxX - minX)) / 2 - scale * minX;
        offsetY = MARGIN + ((SIZE - 2 * MARGIN) - scale * (maxY - minY)) / 2 - scale * minY;
    }

    /**
     * Writes one PNG per stage into {@code dir} (created if needed), each name starting with
     * {@code prefix}; returns the files written. The stroke must be valid.
     */
    public static List<Path> write(Stroke validStroke, Path dir, String prefix) throws IOException {
        StageFigures f = new StageFigures(validStroke);
        Files.createDirectories(dir);
        Map<String, BufferedImage> images = new LinkedHashMap<>();
        images.put("1-stroke", f.stroke());
        images.put("2-convex-split", f.convexSplit());
        images.put("3-approximate-cdt", f.triangulation(f.stages.approximate(), "approximate CDT (thesis): convex pieces joined"));
        images.put("4-cdt", f.triangulation(f.stages.flipped(), "constrained Delaunay triangulation after " + f.stages.flips() + " Lawson flips"));
        images.put("5-chordal-axis", f.chordalAxis());
        images.put("6-pruning", f.pruning());
        images.put("7-final", f.finalTriangulation());
        List<Path> written = new ArrayList<>();
        for (Map.Entry<String, BufferedImage> e : images.entrySet()) {
            Path target = dir.resolve(prefix + e.getKey() + ".png");
            writePng(e.getValue(), target);
            written.add(target);
        }
        return written;
    }

    private BufferedImage stroke() {
        Graphics2D g = canvas();
        BufferedImage img = image;
        fillPolygon(g);
        outline(g, INK, 2f);
        for (int i = 0; i < polygon.size(); i++) {
            dot(g, polygon.point(i), INK, 3);
        }
        caption(g, "stroke: " + polygon.size() + " points");
        g.dispose();
        return img;
    }

    private BufferedImage convexSplit() {
        Graphics2D g = canvas();
        BufferedImage img = image;
        fillPolygon(g);
        outline(g, INK, 2f);
        g.setColor(SPLIT);
        g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f, new float[] {8f, 5f}, 0f));
        for (int[] d : stages.diagonals()) {
            line(g, polygon.point(d[0]), polygon.point(d[1]));
        }
        caption(g, "convex split: " + stages.convexPieces().size() + " convex pieces, " + stages.diagonals().size() + " diagonals");
        g.dispose();
        return img;
    }

    private BufferedImage triangulation(Triangulation t, String text) {
        Graphics2D g = canvas();
        BufferedImage img = image;
        fillPolygon(g);
        edges(g, t.points(), t.triangles(), FAINT, 1f);
        outline(g, INK, 2f);
        caption(g, text + ": " + t.triangles().size() + " triangles");
        g.dispose();
        return img;
    }

    private BufferedImage chordalAxis() {
        Graphics2D g = canvas();
        BufferedImage img = image;
        fillPolygon(g);
        edges(g, stages.flipped().points(), stages.flipped().triangles(), FAINT, 1f);
        outline(g, INK, 2f);
        axis(g, initialAxis.points(), initialAxis.edges());
        for (int j : initialAxis.junctions()) {
            dot(g, initialAxis.points().get(j), SPLIT, 5);
        }
        caption(g, "initial chordal axis: " + initialAxis.terminals().size() + " terminals, "
                + initialAxis.junctions().size() + " junctions");
        g.dispose();
        return img;
    }

    private BufferedImage pruning() {
        Graphics2D g = canvas();
        BufferedImage img = image;
        fillPolygon(g);
        edges(g, stages.flipped().points(), stages.flipped().triangles(), FAINT, 1f);
        List<Point2> pts = polygon.points();
        for (Pruning.Fan fan : pruning.fans()) {
            Path2D.Double p = new Path2D.Double();
            for (int i = 0; i < fan.chain().size(); i++) {
                Point2 q = screen(pts.get(fan.chain().get(i)));
                if (i == 0) {
                    p.moveTo(q.x(), q.y());
                } else {
                    p.lineTo(q.x(), q.y());
                }
            }
            p.closePath();
            g.setColor(new Color(250, 200, 120, 150));
            g.fill(p);
            Point2 a = pts.get(fan.edgeFrom()), b = pts.get(fan.edgeTo());
            Point2 m = new Point2((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);
            double r = Math.hypot(a.x() - b.x(), a.y() - b.y()) / 2 * scale;
            Point2 c = screen(m);
            g.setColor(SPLIT);
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Ellipse2D.Double(c.x() - r, c.y() - r, 2 * r, 2 * r));
            dot(g, fan.center(), AXIS, 5);
        }
        outline(g, INK, 2f);
        caption(g, "pruning: " + pruning.fans().size() + " terminal polygons, the circles on their last edges");
        g.dispose();
        return img;
    }

    private BufferedImage finalTriangulation() {
        Graphics2D g = canvas();
        BufferedImage img = image;
        ChordalTriangulation t = pruning.triangulation();
        fillPolygon(g);
        edges(g, t.points(), t.triangles(), FAINT, 1f);
        outline(g, INK, 2f);
        axis(g, t.points(), t.axis());
        for (int j : t.junctions()) {
            dot(g, t.points().get(j), SPLIT, 5);
        }
        for (int e : t.terminals()) {
            dot(g, t.points().get(e), AXIS, 5);
        }
        caption(g, "final triangulation: " + t.triangles().size() + " triangles, " + t.chordalCount() + " chordal points");
        g.dispose();
        return img;
    }

    // ---- drawing helpers --------------------------------------------------------------------

    private BufferedImage image;

    private Graphics2D canvas() {
        image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, SIZE, SIZE);
        return g;
    }

    private void fillPolygon(Graphics2D g) {
        g.setColor(FILL);
        g.fill(path());
    }

    private void outline(Graphics2D g, Color color, float width) {
        g.setColor(color);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path());
    }

    private Path2D.Double path() {
        Path2D.Double p = new Path2D.Double();
        for (int i = 0; i < polygon.size(); i++) {
            Point2 q = screen(polygon.point(i));
            if (i == 0) {
                p.moveTo(q.x(), q.y());
            } else {
                p.lineTo(q.x(), q.y());
            }
        }
        p.closePath();
        return p;
    }

    private void edges(Graphics2D g, List<Point2> pts, List<Triangle> tris, Color color, float width) {
        g.setColor(color);
        g.setStroke(new BasicStroke(width));
        for (Triangle t : tris) {
            for (int i = 0; i < 3; i++) {
                line(g, pts.get(t.corner(i)), pts.get(t.corner((i + 1) % 3)));
            }
        }
    }

    private void axis(Graphics2D g, List<Point2> pts, List<AxisEdge> edges) {
        g.setColor(AXIS);
        g.setStroke(new BasicStroke(2.2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (AxisEdge e : edges) {
            line(g, pts.get(e.from()), pts.get(e.to()));
        }
    }

    private void line(Graphics2D g, Point2 a, Point2 b) {
        Point2 p = screen(a), q = screen(b);
        g.draw(new Line2D.Double(p.x(), p.y(), q.x(), q.y()));
    }

    private void dot(Graphics2D g, Point2 p, Color color, double r) {
        Point2 q = screen(p);
        g.setColor(color);
        g.fill(new Ellipse2D.Double(q.x() - r, q.y() - r, 2 * r, 2 * r));
    }

    private void caption(Graphics2D g, String text) {
        g.setColor(INK);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 15));
        g.drawString(text, 12, SIZE - 14);
    }

    private Point2 screen(Point2 p) {
        return new Point2(offsetX + scale * p.x(), offsetY + scale * p.y());
    }

    private static void writePng(BufferedImage img, Path target) throws IOException {
        AtomicFile.write(target, out -> {
            if (!ImageIO.write(img, "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
    }
}
