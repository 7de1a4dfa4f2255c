package org.teddyx.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import javax.swing.JPanel;
import org.teddyx.ui.StageOverlay.Stage;

/**
 * The white sketchpad pane (thesis appendix, step 3): press, drag and release draws one stroke,
 * shown as it is drawn. Once a stroke is drawn no other can be until File > Clear Sketchpad;
 * a stroke the pipeline rejects is shown in red with the reason, and the pad takes a new one.
 * Over an accepted stroke it draws the pipeline's stage overlays that are switched on.
 * Coordinates are the pad's own pixels (x right, y down), as the thesis's determinant test assumes.
 */
public final class Sketchpad extends JPanel {
    private static final long serialVersionUID = 1L;

    /** A stroke needs this many distinct points to enclose anything. */
    public static final int MIN_POINTS = 3;

    /** What the pad tells the window. */
    public interface StrokeListener {
        /** A stroke was drawn (the pad is now locked until cleared or the stroke is rejected). */
        void strokeFinished(SketchedStroke stroke);

        /** The user pressed on the pad while a stroke is already on it. */
        default void strokeRefused() { }
    }

    private static final Color INK = new Color(40, 40, 60);
    private static final Color REJECTED = new Color(200, 30, 30);
    private static final Color HINT = new Color(150, 150, 160);
    private static final Map<Stage, Color> STAGE_COLOURS = new EnumMap<>(Map.of(
            Stage.POLYGON, new Color(40, 40, 60),
            Stage.CONVEX_SPLITS, new Color(230, 140, 20),
            Stage.CDT, new Color(70, 110, 200),
            Stage.CHORDAL_AXIS, new Color(200, 30, 90),
            Stage.PRUNED_TRIANGULATION, new Color(40, 150, 80)));

    private final transient List<double[]> drawing = new ArrayList<>();
    private boolean inStroke;
    private transient SketchedStroke stroke;
    private boolean locked;
    private String rejection;
    private transient double[] rejectionWhere;
    private final transient Map<Stage, StageOverlay> overlays = new EnumMap<>(Stage.class);
    private final transient Set<Stage> visible = EnumSet.of(Stage.POLYGON, Stage.CHORDAL_AXIS, Stage.PRUNED_TRIANGULATION);
    private transient StrokeListener listener = s -> { };
    /** While set, a stroke drawn on the locked pad is a new part of the figure, handed here (Edit > Add Parts). */
    private transient java.util.function.Consumer<SketchedStroke> partListener;
    /** The parts' strokes drawn since the figure's own, shown in their colour until the pad is cleared. */
    private final transient List<SketchedStroke> parts = new ArrayList<>();
    private boolean inPart;
    private static final Color PART = new Color(200, 110, 20);

    public Sketchpad() {
        setBackground(Color.WHITE);
        setPreferredSize(new Dimension(480, 480));
        MouseAdapter mouse = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                press(e.getX(), e.getY());
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                drag(e.getX(), e.getY());
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                release();
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
    }

    public void setStrokeListener(StrokeListener l) {
        this.listener = l;
    }

    /**
     * Strokes drawn on the locked pad become new parts, each handed to {@code l}; {@code null}:
     * the pad takes one stroke again, as the thesis's does.
     */
    public void setPartListener(java.util.function.Consumer<SketchedStroke> l) {
        this.partListener = l;
    }

    /** The parts' strokes drawn since the pad was last cleared. */
    public List<SketchedStroke> partStrokes() {
        return List.copyOf(parts);
    }

    private void press(double x, double y) {
        if (locked && partListener != null && rejection == null) {
            drawing.clear();
            drawing.add(new double[] {x, y});
            inStroke = true;
            inPart = true;
            repaint();
            return;
        }
        if (locked) {
            listener.strokeRefused();
            return;
        }
        stroke = null;
        rejection = null;
        rejectionWhere = null;
        overlays.clear();
        drawing.clear();
        drawing.add(new double[] {x, y});
        inStroke = true;
        repaint();
    }

    private void drag(double x, double y) {
        if (!inStroke) {
            return;
        }
        double[] last = drawing.get(drawing.size() - 1);
        if (last[0] != x || last[1] != y) {
            drawing.add(new double[] {x, y});
            repaint();
        }
    }

    private void release() {
        if (!inStroke) {
            return;
        }
        inStroke = false;
        double[] xy = new double[2 * drawing.size()];
        for (int i = 0; i < drawing.size(); i++) {
            xy[2 * i] = drawing.get(i)[0];
            xy[2 * i + 1] = drawing.get(i)[1];
        }
        drawing.clear();
        if (inPart) {
            inPart = false;
            SketchedStroke part = new SketchedStroke(xy);
            java.util.function.Consumer<SketchedStroke> l = partListener;
            if (part.pointCount() >= MIN_POINTS && l != null) {
                parts.add(part);
                l.accept(part);
            }
            repaint();
            return;
        }
        stroke = new SketchedStroke(xy);
        if (stroke.pointCount() < MIN_POINTS) {
            rejectStroke("a stroke needs at least " + MIN_POINTS + " distinct points; press, drag around a shape and release",
                    null);
            return;
        }
        locked = true;
        repaint();
        listener.strokeFinished(stroke);
    }

    /** Puts {@code s} on the pad as if drawn (File > Open Stroke): the pad is locked; the listener is not told. */
    public void setStroke(SketchedStroke s) {
        clear();
        stroke = s;
        locked = true;
        repaint();
    }

    /** The stroke on the pad (drawn, opened or rejected), if any. */
    public Optional<SketchedStroke> stroke() {
        return Optional.ofNullable(stroke);
    }

    /** Whether the pad refuses new strokes until cleared. */
    public boolean isLocked() {
        return locked;
    }

    /** The pipeline refused the stroke: show it in red with {@code reason} and take a new stroke. */
    public void rejectStroke(String reason, double[] where) {
        rejection = reason;
        rejectionWhere = where == null ? null : where.clone();
        overlays.clear();
        locked = false;
        repaint();
    }

    /** A part's stroke that made no part: it leaves the pad. */
    public void dropPart(SketchedStroke part) {
        parts.remove(part);
        repaint();
    }

    /** The reason shown under "invalid stroke", or {@code null}. */
    public String rejection() {
        return rejection;
    }

    /** Shows the pipeline's stage overlays for the stroke on the pad. */
    public void showOverlays(List<StageOverlay> stages) {
        overlays.clear();
        for (StageOverlay o : stages) {
            overlays.put(o.stage(), o);
        }
        repaint();
    }

    /** The overlays the pad holds, whether switched on or not. */
    public List<StageOverlay> overlays() {
        return List.copyOf(overlays.values());
    }

    public void setOverlayVisible(Stage stage, boolean on) {
        if (on) {
            visible.add(stage);
        } else {
            visible.remove(stage);
        }
        repaint();
    }

    public boolean isOverlayVisible(Stage stage) {
        return visible.contains(stage);
    }

    /** The colour a stage's overlay is drawn in (for the legend and the View menu). */
    public static Color stageColour(Stage stage) {
        return STAGE_COLOURS.get(stage);
    }

    /** Forgets the stroke and its overlays: File > Clear Sketchpad. */
    public void clear() {
        drawing.clear();
        parts.clear();
        inStroke = false;
        inPart = false;
        stroke = null;
        locked = false;
        rejection = null;
        rejectionWhere = null;
        overlays.clear();
        repaint();
    }

    /** The pad as it looks now, at its current size: File > Save Sketchpad as PNG. */
    public BufferedImage toImage() {
        int w = Math.max(1, getWidth()), h = Math.max(1, getHeight());
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setColor(getBackground());
            g.fillRect(0, 0, w, h);
            paintPad(g, w, h, false);
        } finally {
            g.dispose();
        }
        return img;
    }

    @Override
    protected void paintComponent(Graphics g) {
        super.paintComponent(g);
        paintPad((Graphics2D) g, getWidth(), getHeight(), true);
    }

    private void paintPad(Graphics2D g, int w, int h, boolean withHints) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        if (inStroke && !inPart) {
            drawPath(g, drawing, false, INK, 2f);
            return;
        }
        if (inStroke) {
            drawPath(g, drawing, false, PART, 2f);
        }
        for (SketchedStroke part : parts) {
            List<double[]> pts = new ArrayList<>();
            for (int i = 0; i < part.pointCount(); i++) {
                pts.add(new double[] {part.x(i), part.y(i)});
            }
            drawPath(g, pts, true, PART, 2f);
        }
        if (stroke == null) {
            if (withHints) {
                centredText(g, "Draw a closed stroke here: press, drag, release", w, h / 2);
            }
            return;
        }
        List<double[]> pts = new ArrayList<>();
        for (int i = 0; i < stroke.pointCount(); i++) {
            pts.add(new double[] {stroke.x(i), stroke.y(i)});
        }
        if (rejection != null) {
            drawPath(g, pts, true, REJECTED, 2f);
            if (rejectionWhere != null) {
                // A ring a person sees at once, around the place to draw differently.
                g.setStroke(new BasicStroke(3f));
                g.draw(new Ellipse2D.Double(rejectionWhere[0] - 14, rejectionWhere[1] - 14, 28, 28));
            }
            StrokeProblem problem = StrokeProblem.of(rejection, rejectionWhere != null);
            banner(g, problem.headline(), problem.details().isEmpty() ? "" : "Invalid stroke: " + problem.details(), w);
            return;
        }
        for (Stage s : Stage.values()) {
            StageOverlay o = overlays.get(s);
            if (o != null && visible.contains(s)) {
                drawOverlay(g, o);
            }
        }
        if (!(overlays.containsKey(Stage.POLYGON) && visible.contains(Stage.POLYGON))) {
            drawPath(g, pts, true, INK, 2f);
        }
        legend(g, h);
    }

    private static void drawOverlay(Graphics2D g, StageOverlay o) {
        Color c = STAGE_COLOURS.get(o.stage());
        double[] t = o.triangles();
        for (int i = 0; i < t.length; i += 6) {
            Path2D tri = new Path2D.Double();
            tri.moveTo(t[i], t[i + 1]);
            tri.lineTo(t[i + 2], t[i + 3]);
            tri.lineTo(t[i + 4], t[i + 5]);
            tri.closePath();
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 40));
            g.fill(tri);
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 160));
            g.setStroke(new BasicStroke(1f));
            g.draw(tri);
        }
        double[] s = o.segments();
        boolean axis = o.stage() == Stage.CHORDAL_AXIS;
        boolean splits = o.stage() == Stage.CONVEX_SPLITS;
        g.setColor(c);
        g.setStroke(splits ? new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {6, 4}, 0)
                : new BasicStroke(axis ? 3f : 2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (int i = 0; i < s.length; i += 4) {
            g.draw(new Line2D.Double(s[i], s[i + 1], s[i + 2], s[i + 3]));
        }
    }

    private static void drawPath(Graphics2D g, List<double[]> pts, boolean closed, Color colour, float width) {
        if (pts.size() < 2) {
            return;
        }
        Path2D path = new Path2D.Double();
        path.moveTo(pts.get(0)[0], pts.get(0)[1]);
        for (double[] p : pts.subList(1, pts.size())) {
            path.lineTo(p[0], p[1]);
        }
        if (closed) {
            path.closePath();
        }
        g.setColor(colour);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path);
    }

    private void legend(Graphics2D g, int h) {
        g.setFont(getFont().deriveFont(Font.PLAIN, 11f));
        FontMetrics fm = g.getFontMetrics();
        int y = h - 8;
        for (int i = Stage.values().length - 1; i >= 0; i--) {
            Stage s = Stage.values()[i];
            if (!overlays.containsKey(s) || !visible.contains(s)) {
                continue;
            }
            g.setColor(STAGE_COLOURS.get(s));
            g.fillRect(8, y - fm.getAscent() + 2, 10, 10);
            g.setColor(INK);
            g.drawString(s.title(), 24, y);
            y -= fm.getHeight();
        }
    }

    /** The refusal: what to do in bold, then the pipeline's details in a smaller type; both wrap to the pad. */
    private void banner(Graphics2D g, String headline, String details, int w) {
        Font bold = getFont().deriveFont(Font.BOLD, 13f), small = getFont().deriveFont(Font.PLAIN, 11f);
        FontMetrics fb = g.getFontMetrics(bold), fs = g.getFontMetrics(small);
        List<String> lines = wrap(headline, fb, w - 20);
        List<String> more = details.isEmpty() ? List.of() : wrap(details, fs, w - 20);
        int height = lines.size() * fb.getHeight() + more.size() * fs.getHeight() + 8;
        g.setColor(new Color(255, 235, 235));
        g.fillRect(0, 0, w, height);
        g.setColor(REJECTED);
        g.setFont(bold);
        int y = 4 + fb.getAscent();
        for (String line : lines) {
            g.drawString(line, 10, y);
            y += fb.getHeight();
        }
        g.setFont(small);
        y += fs.getAscent() - fb.getAscent();
        for (String line : more) {
            g.drawString(line, 10, y);
            y += fs.getHeight();
        }
    }

    private static List<String> wrap(String text, FontMetrics fm, int width) {
        List<String> lines = new ArrayList<>();
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            if (line.length() > 0 && fm.stringWidth(line + " " + word) > width) {
                lines.add(line.toString());
                line.setLength(0);
            }
            if (line.length() > 0) {
                line.append(' ');
            }
            line.append(word);
        }
        lines.add(line.toString());
        return lines;
    }

    private void centredText(Graphics2D g, String text, int w, int y) {
        g.setFont(getFont().deriveFont(Font.ITALIC, 14f));
        g.setColor(HINT);
        g.drawString(text, (w - g.getFontMetrics().stringWidth(text)) / 2, y);
    }
}
