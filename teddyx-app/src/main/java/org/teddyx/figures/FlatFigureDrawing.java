package org.teddyx.figures;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import org.teddyx.geometry.inflation.PlanarFigure;

/**
 * Draws a flat figure as the thesis's triangulation illustrations do (Illustrations 18, 21, 24):
 * the triangles, the stroke's outline, and the chordal axis with its points.
 */
public final class FlatFigureDrawing {
    private FlatFigureDrawing() {}

    /** The figure fitted into a {@code width} x {@code height} image, y up. */
    public static BufferedImage draw(PlanarFigure figure, int width, int height) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            Fit fit = Fit.of(figure, width, height);
            g.setStroke(new BasicStroke(1f));
            for (int t = 0; t < figure.triangleCount(); t++) {
                Path2D.Double path = new Path2D.Double();
                for (int c = 0; c < 3; c++) {
                    int p = figure.corner(t, c);
                    if (c == 0) {
                        path.moveTo(fit.x(figure.x(p)), fit.y(figure.y(p)));
                    } else {
                        path.lineTo(fit.x(figure.x(p)), fit.y(figure.y(p)));
                    }
                }
                path.closePath();
                g.setColor(new Color(0xEEF3FA));
                g.fill(path);
                g.setColor(new Color(0x8899AA));
                g.draw(path);
            }
            g.setStroke(new BasicStroke(2f));
            for (int t = 0; t < figure.triangleCount(); t++) {
                for (int c = 0; c < 3; c++) {
                    int a = figure.corner(t, c), b = figure.corner(t, (c + 1) % 3);
                    if (!figure.isChordal(a) && !figure.isChordal(b)) { // in a well-formed figure, the stroke
                        g.setColor(Color.BLACK);
                        g.draw(new Line2D.Double(fit.x(figure.x(a)), fit.y(figure.y(a)), fit.x(figure.x(b)), fit.y(figure.y(b))));
                    }
                }
            }
            g.setColor(new Color(0xCC2222));
            g.setStroke(new BasicStroke(2.5f));
            for (int e = 0; e < figure.axisEdgeCount(); e++) {
                int a = figure.axisEnd(e, 0), b = figure.axisEnd(e, 1);
                g.draw(new Line2D.Double(fit.x(figure.x(a)), fit.y(figure.y(a)), fit.x(figure.x(b)), fit.y(figure.y(b))));
            }
            for (int p = 0; p < figure.pointCount(); p++) {
                if (figure.isChordal(p)) {
                    g.fill(new Ellipse2D.Double(fit.x(figure.x(p)) - 3, fit.y(figure.y(p)) - 3, 6, 6));
                }
            }
        } finally {
            g.dispose();
        }
        return image;
    }

    /** Maps figure coordinates into the image with a margin, keeping the aspect ratio, y up. */
    record Fit(double scale, double offsetX, double offsetY, int height) {
        static Fit of(PlanarFigure figure, int width, int height) {
            double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
            for (int p = 0; p < figure.pointCount(); p++) {
                minX = Math.min(minX, figure.x(p));
                maxX = Math.max(maxX, figure.x(p));
                minY = Math.min(minY, figure.y(p));
                maxY = Math.max(maxY, figure.y(p));
            }
            double margin = 0.06 * Math.min(width, height);
            double scale = Math.min((width - 2 * margin) / Math.max(maxX - minX, 1e-12), (height - 2 * margin) / Math.max(maxY - minY, 1e-12));
            double offsetX = (width - scale * (maxX - minX)) / 2 - scale * minX;
            double offsetY = (height - scale * (maxY - minY)) / 2 - scale * minY;
            return new Fit(scale, offsetX, offsetY, height);
        }

        double x(double fx) {
            return offsetX + scale * fx;
        }

        double y(double fy) {
            return height - (offsetY + scale * fy);
        }
    }
}
