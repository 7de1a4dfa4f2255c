package org.teddyx.figures;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.teddyx.geometry.Point2;
import org.teddyx.io.AtomicFile;

/**
 * A square picture of part of the stroke's plane, drawn with Java2D in software: a fitted view
 * of a box of the plane (the stroke's own y-down coordinates), and the strokes the 2D
 * illustrations are made of (lines, dots, circles, polygons, captions).
 */
final class PlaneCanvas {
    static final int SIZE = 720;
    private static final int MARGIN = 40;
    static final Color INK = new Color(30, 30, 30);
    static final Color FAINT = new Color(150, 150, 160);
    static final Color AXIS = new Color(200, 40, 40);
    static final Color SPLIT = new Color(30, 90, 200);
    static final Color FILL = new Color(240, 236, 225);

    private final BufferedImage image;
    private final Graphics2D g;
    private final double scale, offsetX, offsetY;

    /** A blank canvas showing the bounding box of {@code fit}. */
    PlaneCanvas(List<Point2> fit) {
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (Point2 p : fit) {
            minX = Math.min(minX, p.x());
            maxX = Math.max(maxX, p.x());
            minY = Math.min(minY, p.y());
            maxY = Math.max(maxY, p.y());
        }
        double span = Math.max(maxX - minX, maxY - minY);
        scale = (SIZE - 2 * MARGIN) / (span > 0 ? span : 1);
        offsetX = MARGIN + ((SIZE - 2 * MARGIN) - scale * (maxX - minX)) / 2 - scale * minX;
        offsetY = MARGIN + ((SIZE - 2 * MARGIN) - scale * (maxY - minY)) / 2 - scale * minY;
        image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, SIZE, SIZE);
    }

    /** The finished picture; the canvas is not drawn on after this. */
    BufferedImage done() {
        g.dispose();
        return image;
    }

    /** The closed polygon through {@code points}, filled. */
    void fill(List<Point2> points, Color color) {
        g.setColor(color);
        g.fill(path(points));
    }

    /** The closed polygon through {@code points}, outlined. */
    void outline(List<Point2> points, Color color, float width) {
        g.setColor(color);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path(points));
    }

    void line(Point2 a, Point2 b, Color color, float width) {
        g.setColor(color);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        drawLine(a, b);
    }

    void dashed(Point2 a, Point2 b, Color color, float width) {
        g.setColor(color);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f, new float[] {8f, 5f}, 0f));
        drawLine(a, b);
    }

    /** A filled dot of {@code radius} pixels. */
    void dot(Point2 p, Color color, double radius) {
        Point2 q = screen(p);
        g.setColor(color);
        g.fill(new Ellipse2D.Double(q.x() - radius, q.y() - radius, 2 * radius, 2 * radius));
    }

    /** A ring of {@code radius} pixels about a point. */
    void ring(Point2 p, Color color, double radius, float width) {
        Point2 q = screen(p);
        g.setColor(color);
        g.setStroke(new BasicStroke(width));
        g.draw(new Ellipse2D.Double(q.x() - radius, q.y() - radius, 2 * radius, 2 * radius));
    }

    /** The circle of the plane about {@code centre} with the given radius in plane units. */
    void circle(Point2 centre, double radius, Color color, float width) {
        Point2 c = screen(centre);
        double r = radius * scale;
        g.setColor(color);
        g.setStroke(new BasicStroke(width));
        g.draw(new Ellipse2D.Double(c.x() - r, c.y() - r, 2 * r, 2 * r));
    }

    /** The circle through three points (nothing when they are collinear). */
    void circumcircle(Point2 a, Point2 b, Point2 c, Color color, float width) {
        double bx = b.x() - a.x(), by = b.y() - a.y(), cx = c.x() - a.x(), cy = c.y() - a.y();
        double d = 2 * (bx * cy - by * cx);
        if (d == 0) {
            return;
        }
        double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
        circle(new Point2(a.x() + ux, a.y() + uy), Math.hypot(ux, uy), color, width);
    }

    /** A short label beside a point. */
    void label(Point2 p, String text, Color color) {
        Point2 q = screen(p);
        g.setColor(color);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
        g.drawString(text, (float) q.x() + 7, (float) q.y() - 7);
    }

    /** The caption along the bottom edge, broken into lines at spaces where it is wider than the picture. */
    void caption(String text) {
        g.setColor(INK);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 15));
        FontMetrics m = g.getFontMetrics();
        List<String> lines = new ArrayList<>();
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            String longer = line.length() == 0 ? word : line + " " + word;
            if (line.length() > 0 && m.stringWidth(longer) > SIZE - 24) {
                lines.add(line.toString());
                line = new StringBuilder(word);
            } else {
                line = new StringBuilder(longer);
            }
        }
        lines.add(line.toString());
        int y = SIZE - 14 - (lines.size() - 1) * m.getHeight();
        // A light band behind the text, so the drawing under it does not make it hard to read.
        g.setColor(new Color(255, 255, 255, 210));
        g.fillRect(0, y - m.getAscent() - 4, SIZE, SIZE - (y - m.getAscent() - 4));
        g.setColor(INK);
        for (String l : lines) {
            g.drawString(l, 12, y);
            y += m.getHeight();
        }
    }

    /** A title along the top edge. */    void title(String text) {
        g.setColor(INK);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        g.drawString(text, 12, 22);
    }

    private void drawLine(Point2 a, Point2 b) {
        Point2 p = screen(a), q = screen(b);
        g.draw(new Line2D.Double(p.x(), p.y(), q.x(), q.y()));
    }

    private Path2D.Double path(List<Point2> points) {
        Path2D.Double p = new Path2D.Double();
        for (int i = 0; i < points.size(); i++) {
            Point2 q = screen(points.get(i));
            if (i == 0) {
                p.moveTo(q.x(), q.y());
            } else {
                p.lineTo(q.x(), q.y());
            }
        }
        p.closePath();
        return p;
    }

    private Point2 screen(Point2 p) {
        return new Point2(offsetX + scale * p.x(), offsetY + scale * p.y());
    }

    /** Writes a picture as PNG, atomically. */
    static void writePng(BufferedImage img, Path target) throws IOException {
        AtomicFile.write(target, out -> {
            if (!ImageIO.write(img, "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
    }
}
