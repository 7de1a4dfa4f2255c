package org.teddyx.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JPanel;

/**
 * The white sketchpad pane: press, drag and release draws one stroke, shown as it is drawn.
 * Coordinates are the pad's own (x right, y down), as the thesis's determinant test assumes.
 */
public final class Sketchpad extends JPanel {
    private static final long serialVersionUID = 1L;

    /** Told of each finished stroke: the points in drawing order. */
    public interface StrokeListener {
        void strokeFinished(List<double[]> points);
    }

    private final List<double[]> points = new ArrayList<>();
    private transient StrokeListener listener = p -> { };
    private boolean drawing;

    public Sketchpad() {
        setBackground(Color.WHITE);
        setPreferredSize(new Dimension(480, 480));
        MouseAdapter mouse = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                points.clear();
                points.add(new double[] {e.getX(), e.getY()});
                drawing = true;
                repaint();
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (drawing) {
                    points.add(new double[] {e.getX(), e.getY()});
                    repaint();
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (drawing) {
                    drawing = false;
                    listener.strokeFinished(List.copyOf(points));
                    repaint();
                }
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
    }

    public void setStrokeListener(StrokeListener l) {
        this.listener = l;
    }

    /** Forgets the stroke: File > Clear Sketchpad. */
    public void clear() {
        points.clear();
        drawing = false;
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        super.paintComponent(g);
        Graphics2D g2 = (Graphics2D) g;
        g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        if (points.size() > 1) {
            Path2D path = new Path2D.Double();
            path.moveTo(points.get(0)[0], points.get(0)[1]);
            for (double[] p : points.subList(1, points.size())) {
                path.lineTo(p[0], p[1]);
            }
            if (!drawing) {
                path.closePath();
            }
            g2.setColor(new Color(40, 40, 60));
            g2.setStroke(new BasicStroke(2f));
            g2.draw(path);
        }
    }
}
