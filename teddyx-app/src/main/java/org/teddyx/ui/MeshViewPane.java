package org.teddyx.ui;

import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.awt.Dimension;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.SwingUtilities;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.Arcball;
import org.teddyx.render.CameraMatrices;
import org.teddyx.render.GpuMesh;
import org.teddyx.render.CursorSnapshot;
import org.teddyx.render.LiveGpuMesh;
import org.teddyx.render.LiveMeshBuffers;
import org.teddyx.render.MeshBuffers;
import org.teddyx.render.MeshRenderer;
import org.teddyx.render.ViewPose;
import org.teddyx.sculpt.ToolInput;

/**
 * The Mesh Viewing Pane: the figure drawn with JOGL from vertex and normal buffers, one
 * {@code glDrawArrays} per frame out of vertex buffer objects filled once per figure. Drag to
 * turn it (arcball), wheel to zoom; the haptic cursor and its force are drawn from the last
 * {@link CursorSnapshot} given, and not at all without one.
 *
 * <p>While a figure is sculpted, the pane draws its {@link LiveMeshBuffers} instead, sending only
 * the triangles each edit touched to the graphics card; in mouse mode the left button engages
 * the tool where the pointer's ray meets the surface, and the right button turns the figure.
 */
public final class MeshViewPane extends GLJPanel implements GLEventListener {
    private static final long serialVersionUID = 1L;

    /** One wheel notch zooms by this factor. */
    public static final double ZOOM_PER_NOTCH = 1.1;

    /** A figure with its draw buffers, replaced as a whole so a frame never mixes two figures. */
    /** A figure on screen and the bounds the camera frames (its own, or an earlier figure's when it was edited in place). */
    private record Shown(TriangleMesh mesh, MeshBuffers buffers, double[] framing) { }

    private transient volatile Shown shown;
    private transient volatile CursorSnapshot cursor;
    private transient volatile PointerInput pointer;
    private transient volatile java.util.function.Consumer<ViewPose> poseListener;
    private transient volatile ViewPose pose = ViewPose.threeQuarter();
    private transient volatile CameraMatrices lastCamera;
    private transient GpuMesh gpu;
    private transient Shown uploaded;
    private transient volatile LiveMeshBuffers live;
    private transient LiveGpuMesh liveGpu;
    private transient volatile ToolInput sculptInput;
    /** The sculpting tool's radius in figure units while sculpting with the mouse, else 0; and the pointer over the pane. */
    private transient volatile double toolRadius;
    private transient volatile java.awt.Point toolPointer;
    /** Receives strokes drawn over the view (cutting, smoothing); while set, the view is orthographic. */
    private transient volatile OverlayStrokeInput strokeInput;
    /** The stroke being drawn over the view, in pane pixels, and its brush's half width in figure units. */
    private transient volatile java.util.List<java.awt.Point> overlayStroke;
    private transient volatile double overlayBrush;
    /** A stroke drawn over the view that waits for the next one (an extrusion's base), in pane pixels. */
    private transient volatile double[][] pendingStroke;
    /** The same base lifted onto the figure (its own frame), drawn where the turned view shows it. */
    private transient volatile double[] pendingLoop;
    /** The outline's colour: a cyan the clay and the background never take, so it is seen (and found) on both. */
    static final java.awt.Color TOOL_OUTLINE = new java.awt.Color(0, 200, 225);
    private final transient AtomicLong frames = new AtomicLong();
    private int width = 1;
    private int height = 1;

    public MeshViewPane(TriangleMesh initial) {
        super(new GLCapabilities(GLProfile.get(GLProfile.GL2)));
        setPreferredSize(new Dimension(520, 480));
        setMinimumSize(new Dimension(160, 120));
        addGLEventListener(this);
        showFigure(initial, MeshBuffers.of(initial));
        MouseAdapter mouse = new MouseAdapter() {
            private double[] grabbed;
            private ViewPose grabbedPose;

            @Override
            public void mousePressed(MouseEvent e) {
                if (strokeInput != null && SwingUtilities.isLeftMouseButton(e)) {
                    java.util.List<java.awt.Point> stroke = new java.util.ArrayList<>();
                    stroke.add(e.getPoint());
                    overlayStroke = stroke;
                    repaint();
                    return;
                }
                if (strokeInput != null && SwingUtilities.isRightMouseButton(e)) {
                    grabbed = Arcball.pointOnBall(e.getX(), e.getY(), getWidth(), getHeight());
                    grabbedPose = pose;
                    return;
                }
                if (sculptInput != null && SwingUtilities.isLeftMouseButton(e)) {
                    aimTool(e, true);
                    return;
                }
                if (sculptInput != null ? SwingUtilities.isRightMouseButton(e) : SwingUtilities.isLeftMouseButton(e)) {
                    grabbed = Arcball.pointOnBall(e.getX(), e.getY(), getWidth(), getHeight());
                    grabbedPose = pose;
                }
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                java.util.List<java.awt.Point> stroke = overlayStroke;
                if (stroke != null && SwingUtilities.isLeftMouseButton(e)) {
                    stroke.add(e.getPoint());
                    repaint();
                    return;
                }
                followTool(e);
                if (sculptInput != null && SwingUtilities.isLeftMouseButton(e)) {
                    aimTool(e, true);
                    return;
                }
                if (grabbed != null) {
                    double[] now = Arcball.pointOnBall(e.getX(), e.getY(), getWidth(), getHeight());
                    double[] turn = Arcball.dragRotation(grabbed, now);
                    ViewPose p = grabbedPose.turnedBy(turn);
                    setPose(new ViewPose(Arcball.orthonormalize(p.rotation3()), p.zoom()));
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                java.util.List<java.awt.Point> stroke = overlayStroke;
                if (stroke != null && SwingUtilities.isLeftMouseButton(e)) {
                    stroke.add(e.getPoint());
                    overlayStroke = null;
                    repaint();
                    deliver(stroke, e.isShiftDown());
                    return;
                }
                ToolInput tool = sculptInput;
                if (tool != null && SwingUtilities.isLeftMouseButton(e)) {
                    tool.release();
                    return;
                }
                grabbed = null;
            }

            @Override
            public void mouseExited(MouseEvent e) {
                toolPointer = null;
                repaint();
            }

            @Override
            public void mouseMoved(MouseEvent e) {
                followTool(e);
                PointerInput p = pointer;
                if (p != null) {
                    p.moved(e.getX(), e.getY(), getWidth(), getHeight());
                }
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                PointerInput p = pointer;
                if (p != null && !e.isControlDown()) {
                    p.wheel(e.getPreciseWheelRotation());
                    return;
                }
                // Wheel away from the user (negative rotation) brings the figure closer.
                setPose(pose.zoomedBy(Math.pow(ZOOM_PER_NOTCH, -e.getPreciseWheelRotation())));
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    /** Shows another figure, its normals computed; safe from any thread. */
    public void showFigure(TriangleMesh m) {
        showFigure(m, MeshBuffers.of(m));
    }

    /** Shows another figure with prepared buffers (made off the Event Dispatch Thread for big meshes). */
    public void showFigure(TriangleMesh m, MeshBuffers buffers) {
        showFigure(m, buffers, false);
    }

    /**
     * The same; with {@code keepFraming}, the camera stays where it was (an edit of the figure on
     * screen, such as a cut, should not make the view jump), else it fits the new figure.
     */
    public void showFigure(TriangleMesh m, MeshBuffers buffers, boolean keepFraming) {
        Shown before = shown;
        double[] b = m.bounds();
        this.shown = new Shown(m, buffers, keepFraming && before != null && framedWell(before.framing(), b) ? before.framing() : b);
        this.live = null;
        repaint();
    }

    /**
     * Whether a figure of {@code bounds} still shows well in a view framed for {@code framing}:
     * inside it (give or take 2 % of its diagonal, a smoothing's bulge), and not below a third of
     * its size. A figure that grew past it (a part added) is framed anew.
     */
    static boolean framedWell(double[] framing, double[] bounds) {
        double diagonal = 0, size = 0;
        for (int k = 0; k < 3; k++) {
            diagonal += (framing[3 + k] - framing[k]) * (framing[3 + k] - framing[k]);
            size += (bounds[3 + k] - bounds[k]) * (bounds[3 + k] - bounds[k]);
        }
        double slack = 0.02 * Math.sqrt(diagonal);
        for (int k = 0; k < 3; k++) {
            if (bounds[k] < framing[k] - slack || bounds[3 + k] > framing[3 + k] + slack) {
                return false;
            }
        }
        return size * 9 >= diagonal;
    }

    /**
     * Draws a figure being sculpted from its live buffers until {@link #showFigure} is called
     * again; {@code mouseTool}, when not null, receives the left button's ray (mouse mode).
     */
    public void showLive(LiveMeshBuffers buffers, ToolInput mouseTool) {
        this.live = buffers;
        this.sculptInput = mouseTool;
        repaint();
    }

    /** Back from sculpting: shows {@code m} and gives the left button back to turning. */
    public void endLive(TriangleMesh m) {
        ToolInput tool = sculptInput;
        sculptInput = null;
        if (tool != null) {
            tool.release();
        }
        showFigure(m);
    }

    /**
     * A stroke drawn over the view with the left button: its pane pixels, the view it was drawn
     * over (orthographic) and whether Shift was held at its end.
     */
    public interface OverlayStrokeInput {
        void drawn(double[] px, double[] py, CameraMatrices camera, int width, int height, boolean shift);
    }

    /**
     * Gives the left button to drawing strokes over the view, each delivered to {@code input} (the
     * right button turns the view), and shows the view orthographic so a stroke stands for a
     * straight fence through the figure; {@code brush} is the stroke's half width in figure units
     * (0: a thin line). {@code null} gives the left button back to turning, in perspective.
     */
    public void setOverlayStrokeInput(OverlayStrokeInput input, double brush) {
        this.strokeInput = input;
        this.overlayBrush = brush;
        this.overlayStroke = null;
        repaint();
    }

    /** Keeps {@code xy} (pane pixels, {x...}, {y...}) drawn over the view until replaced; {@code null} removes it. */
    public void setPendingStroke(double[][] xy) {
        this.pendingStroke = xy;
        repaint();
    }

    /**
     * Keeps the loop {@code xyz} (points of the figure's own frame, x, y, z each) drawn over the
     * view wherever the view turns, until replaced; {@code null} removes it.
     */
    public void setPendingLoop(double[] xyz) {
        this.pendingLoop = xyz;
        repaint();
    }

    /** Whether strokes over the view are taken (and the view is orthographic). */
    public boolean takesOverlayStrokes() {
        return strokeInput != null;
    }

    private void deliver(java.util.List<java.awt.Point> stroke, boolean shift) {
        OverlayStrokeInput input = strokeInput;
        CameraMatrices camera = lastCamera;
        if (input == null || camera == null || !camera.orthographic()) {
            return;
        }
        double[] px = new double[stroke.size()], py = new double[stroke.size()];
        for (int i = 0; i < px.length; i++) {
            px[i] = stroke.get(i).x;
            py[i] = stroke.get(i).y;
        }
        input.drawn(px, py, camera, Math.max(1, getWidth()), Math.max(1, getHeight()), shift);
    }

    /** Shows the sculpting tool's outline under the pointer, {@code radius} in figure units; 0 hides it. */
    public void setToolOutline(double radius) {
        this.toolRadius = radius;
        repaint();
    }

    private void followTool(MouseEvent e) {
        if (toolRadius > 0) {
            toolPointer = e.getPoint();
            repaint();
        }
    }

    /**
     * The tool's outline in pane pixels: its centre (the pointer) and radius, the sphere's size
     * where the figure's centre lies in depth; {@code null} when there is none to draw.
     */
    double[] toolOutline() {
        java.awt.Point p = toolPointer;
        CameraMatrices camera = lastCamera;
        double r = toolRadius;
        Shown s = shown;
        LiveMeshBuffers l = live;
        if (p == null || camera == null || !(r > 0)) {
            return null;
        }
        double[] b = l != null ? l.bounds() : s.mesh().bounds();
        double[] mv = camera.modelView(), proj = camera.projection();
        double cx = (b[0] + b[3]) / 2, cy = (b[1] + b[4]) / 2, cz = (b[2] + b[5]) / 2;
        double ez = mv[2] * cx + mv[6] * cy + mv[10] * cz + mv[14];
        double pixels = r * proj[5] * getHeight() / 2 / Math.max(1e-9, -ez);
        return new double[] {p.x, p.y, pixels};
    }

    /** Draws the figure (GL), then over it the sculpting tool's outline under the pointer. */
    @Override
    protected void paintComponent(java.awt.Graphics g) {
        super.paintComponent(g);
        paintOverlayStroke(g);
        double[] o = toolOutline();
        if (o == null) {
            return;
        }
        java.awt.Graphics2D g2 = (java.awt.Graphics2D) g.create();
        try {
            g2.setRenderingHint(java.awt.RenderingHints.KEY_ANTIALIASING, java.awt.RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setStroke(new java.awt.BasicStroke(2f));
            g2.setColor(TOOL_OUTLINE);
            g2.draw(new java.awt.geom.Ellipse2D.Double(o[0] - o[2], o[1] - o[2], 2 * o[2], 2 * o[2]));
        } finally {
            g2.dispose();
        }
    }

    /** Points of the figure's frame in pane pixels of the view {@code camera} draws: {x...}, {y...}. */
    private double[][] projected(double[] xyz, CameraMatrices camera) {
        int n = xyz.length / 3, w = Math.max(1, getWidth()), h = Math.max(1, getHeight());
        double[][] out = new double[2][n];
        double[] c = new double[4];
        for (int i = 0; i < n; i++) {
            camera.project(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], w, h, c);
            out[0][i] = c[0] - 0.5;
            out[1][i] = h - c[1] - 0.5;
        }
        return out;
    }

    /** Draws the stroke being drawn over the view in the tool outline's cyan, with its brush's reach when it has one. */
    private void paintOverlayStroke(java.awt.Graphics g) {
        java.util.List<java.awt.Point> stroke = overlayStroke;
        CameraMatrices camera = lastCamera;
        double[][] pending = pendingLoop != null && camera != null ? projected(pendingLoop, camera) : pendingStroke;
        boolean drawing = stroke != null && !stroke.isEmpty();
        if (!drawing && (pending == null || pending[0].length < 2)) {
            return;
        }
        java.awt.Graphics2D g2 = (java.awt.Graphics2D) g.create();
        try {
            g2.setRenderingHint(java.awt.RenderingHints.KEY_ANTIALIASING, java.awt.RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setColor(TOOL_OUTLINE);
            if (pending != null && pending[0].length > 1) {
                // An extrusion's base, dashed: it waits for its silhouette.
                g2.setStroke(new java.awt.BasicStroke(2f, java.awt.BasicStroke.CAP_ROUND, java.awt.BasicStroke.JOIN_ROUND, 1f,
                        new float[] {6f, 4f}, 0f));
                g2.draw(path(pending[0], pending[1], true));
            }
            if (!drawing) {
                return;
            }
            java.util.List<java.awt.Point> points = java.util.List.copyOf(stroke);
            double[] xs = new double[points.size()], ys = new double[points.size()];
            for (int i = 0; i < xs.length; i++) {
                xs[i] = points.get(i).x;
                ys[i] = points.get(i).y;
            }
            java.awt.geom.Path2D path = path(xs, ys, false);
            double brush = overlayBrush;
            if (brush > 0 && camera != null) {
                // The brush's reach, as wide on screen as it is on the figure.
                float wide = (float) (2 * brush * camera.projection()[5] * getHeight() / 2);
                g2.setColor(new java.awt.Color(TOOL_OUTLINE.getRed(), TOOL_OUTLINE.getGreen(), TOOL_OUTLINE.getBlue(), 70));
                g2.setStroke(new java.awt.BasicStroke(Math.max(2f, wide), java.awt.BasicStroke.CAP_ROUND, java.awt.BasicStroke.JOIN_ROUND));
                g2.draw(path);
                g2.setColor(TOOL_OUTLINE);
            }
            g2.setStroke(new java.awt.BasicStroke(2f, java.awt.BasicStroke.CAP_ROUND, java.awt.BasicStroke.JOIN_ROUND));
            g2.draw(path);
        } finally {
            g2.dispose();
        }
    }

    private static java.awt.geom.Path2D path(double[] xs, double[] ys, boolean closed) {
        java.awt.geom.Path2D.Double path = new java.awt.geom.Path2D.Double();
        path.moveTo(xs[0], ys[0]);
        for (int i = 1; i < xs.length; i++) {
            path.lineTo(xs[i], ys[i]);
        }
        if (closed) {
            path.closePath();
        }
        return path;
    }

    /** Whether a sculpted figure is drawn from live buffers. */
    public boolean isLive() {
        return live != null;
    }

    private void aimTool(MouseEvent e, boolean engaged) {
        ToolInput tool = sculptInput;
        CameraMatrices camera = lastCamera;
        if (tool == null || camera == null) {
            return;
        }
        double[] ray = camera.ray(e.getX() + 0.5, getHeight() - e.getY() - 0.5, Math.max(1, getWidth()), Math.max(1, getHeight()));
        tool.publishRay(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5], engaged);
    }

    /** The figure on screen. */
    public TriangleMesh mesh() {
        return shown.mesh();
    }

    /** Draws the haptic cursor and force from {@code view}; {@code null} hides the cursor. Safe from any thread. */
    public void setCursorSnapshot(CursorSnapshot view) {
        this.cursor = view;
        repaint();
    }

    public CursorSnapshot cursorSnapshot() {
        return cursor;
    }

    public ViewPose pose() {
        return pose;
    }

    public void setPose(ViewPose p) {
        this.pose = p;
        java.util.function.Consumer<ViewPose> l = poseListener;
        if (l != null) {
            l.accept(p);
        }
        repaint();
    }

    /** The pointer moving over the pane without a button, and the wheel, when the mouse is the haptic device. */
    public interface PointerInput {
        /** The pointer is at pane pixel (x, y) of a width x height pane. */
        void moved(int x, int y, int width, int height);

        /** The wheel turned by {@code notches} (negative: away from the user). */
        void wheel(double notches);
    }

    /** Gives the pointer and the wheel (without Ctrl) to {@code input}; {@code null}: the wheel zooms again. */
    public void setPointerInput(PointerInput input) {
        this.pointer = input;
    }

    /** Told of every new pose (a turn, a zoom, a reset), on the thread that set it. */
    public void setPoseListener(java.util.function.Consumer<ViewPose> listener) {
        this.poseListener = listener;
    }

    /** View > Reset View: the three-quarter view, the figure fitted to the pane. */
    public void resetView() {
        setPose(ViewPose.threeQuarter());
    }

    /** View > Front View: the figure unturned, as its stroke was drawn, fitted to the pane. */
    public void frontView() {
        setPose(ViewPose.initial());
    }

    /** The matrices of the last frame drawn, or {@code null} before the first. */
    public CameraMatrices lastCamera() {
        return lastCamera;
    }

    /** How many frames have been drawn since the pane was made. */
    public long framesDrawn() {
        return frames.get();
    }

    @Override
    public void init(GLAutoDrawable drawable) {
        MeshRenderer.init(drawable.getGL().getGL2());
        // A new context (the pane was re-parented or resized past its surface) has no buffers yet.
        gpu = null;
        uploaded = null;
        liveGpu = null;
    }

    @Override
    public void reshape(GLAutoDrawable drawable, int x, int y, int w, int h) {
        width = Math.max(1, w);
        height = Math.max(1, h);
    }

    @Override
    public void display(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        LiveMeshBuffers sculpted = live;
        if (sculpted != null) {
            if (liveGpu == null) {
                liveGpu = new LiveGpuMesh(gl);
            }
            liveGpu.sync(gl, sculpted);
            CameraMatrices camera = CameraMatrices.fit(sculpted.bounds(), pose, width, height, strokeInput != null);
            MeshRenderer.drawScene(gl, camera, liveGpu::draw, cursor);
            lastCamera = camera;
            frames.incrementAndGet();
            return;
        }
        if (liveGpu != null) {
            liveGpu.dispose(gl);
            liveGpu = null;
        }
        Shown s = shown;
        if (s != uploaded) {
            if (gpu != null) {
                gpu.dispose(gl);
            }
            gpu = GpuMesh.upload(gl, s.buffers());
            uploaded = s;
        }
        CameraMatrices camera = CameraMatrices.fit(s.framing(), pose, width, height, strokeInput != null);
        GpuMesh figure = gpu;
        MeshRenderer.drawScene(gl, camera, figure::draw, cursor);
        lastCamera = camera;
        frames.incrementAndGet();
    }

    @Override
    public void dispose(GLAutoDrawable drawable) {
        if (liveGpu != null) {
            liveGpu.dispose(drawable.getGL().getGL2());
            liveGpu = null;
        }
        if (gpu != null) {
            gpu.dispose(drawable.getGL().getGL2());
            gpu = null;
            uploaded = null;
        }
    }
}
