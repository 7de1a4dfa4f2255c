package org.teddyx.ui;

import java.awt.BorderLayout;
import java.awt.Font;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Locale;
import javax.swing.BorderFactory;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenuBar;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSplitPane;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;
import org.teddyx.Version;
import org.teddyx.geometry.extrusion.InvalidExtrusionException;
import org.teddyx.geometry.extrusion.TurnedSilhouette;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.CursorSnapshot;
import org.teddyx.render.MeshBuffers;
import org.teddyx.render.ViewFrame;
import org.teddyx.ui.StageOverlay.Stage;

/**
 * The TeddyX window (thesis appendix, "Running and Using TeddyX"): the sketchpad on the left,
 * the Mesh Viewing Pane on the right, the figure's parameters and a status bar below, and the
 * thesis's menus ({@link WindowMenus}, their file actions in {@link FileActions}).
 * <p>
 * The window owns the figure on screen. Sculpted work is never lost without asking: a figure
 * that would replace a sculpture not saved (a parameter's preview, a new stroke, an opened or
 * exported mesh) is shown only when the user agrees, and Undo brings the sculpture back.
 * The pipeline, every file read and every file write run off the Event Dispatch Thread.
 */
public final class TeddyWindow extends JFrame {
    private static final long serialVersionUID = 1L;

    /** How long the live preview waits after a parameter change for the next one (a held spinner). */
    static final int PREVIEW_DELAY_MS = 150;
    /** What the figure of the stroke on the pad is called, and what it becomes when that stroke goes. */
    static final String FIGURE_OF_STROKE = "the figure of the stroke";
    /** The width the window opens at when the screen has room: the status of a figure fits in two lines. */
    static final int DEFAULT_WIDTH = 1240;
    static final String FIGURE_OF_CLEARED_STROKE = "the figure of the cleared stroke";
    static final String FIGURE_OF_PREVIOUS_STROKE = "the figure of the previous stroke";

    /**
     * The figure on screen: the mesh, its file's normals if it had them, where it came from, and
     * whether it is sculpted work not yet saved (which only the user may throw away).
     */
    record ShownFigure(TriangleMesh mesh, float[] cornerNormals, String source, boolean unsavedSculpture) {
        ShownFigure relabelled(String newSource) {
            return new ShownFigure(mesh, cornerNormals, newSource, unsavedSculpture);
        }
    }

    private final transient FigurePipeline pipeline;
    private final Sketchpad sketchpad = new Sketchpad();
    private final MeshViewPane viewer;
    private final ParameterPanel parameters = new ParameterPanel(FigureParameters.defaults());
    private final ForceGauge gauge = new ForceGauge();
    private final StatusBar statusBar = new StatusBar();
    private final transient FigureBuilds builds;
    private final Timer previewDelay;
    private transient ShownFigure shown;
    private final transient SculptController sculpting;
    private final transient FileActions files;
    private final transient WindowMenus menus;
    /** Figures replaced by a sculpture the user agreed to replace or by an operation, newest first: Undo brings them back. */
    private final transient Deque<ShownFigure> replaced = new ArrayDeque<>();
    /** Figures an Undo took away, newest first: Redo brings them back, until the figure changes otherwise. */
    private final transient Deque<ShownFigure> undone = new ArrayDeque<>();
    private final transient FigureOperations operations = new FigureOperations(this::operationApplied, this::setError);
    private transient boolean addingParts;
    /** Extrusion: the base loop drawn, waiting for its silhouette, and the view it was drawn in. */
    private transient double[][] pendingBase;
    private transient org.teddyx.render.CameraMatrices pendingCamera;
    private transient org.teddyx.geometry.joining.JoinDepth partDepth = org.teddyx.geometry.joining.JoinDepth.FRONT;
    /** The operation a stroke over the view does, or {@code null}: the left button turns the view. */
    private transient FigureOperations.Operation operation;
    private transient DeviceControl devices;
    private final JPanel viewerFooter = new JPanel(new BorderLayout());
    private final PaintToolbar paintBar;
    private transient FigureBuilds.Built lastBuilt;
    /** Whether the replace question is open, and the newest build outcome that arrived meanwhile (handled after it). */
    private transient boolean asking;
    private transient FigureBuilds.Outcome deferred;

    /**
     * @param pipeline turns strokes into overlays and figures
     * @param strokeFiles reads and writes stroke files
     * @param openingFigure shown until the first stroke makes a figure
     */
    public TeddyWindow(FigurePipeline pipeline, StrokeFiles strokeFiles, TriangleMesh openingFigure) {
        super("TeddyX " + Version.get());
        this.pipeline = pipeline;
        this.viewer = new MeshViewPane(openingFigure);
        this.sculpting = new SculptController(viewer, this::setStatus, e -> setError("Sculpting failed: " + e));
        this.shown = new ShownFigure(openingFigure, null, "the sample figure", false);
        this.builds = new FigureBuilds(pipeline, this::buildFinished);
        this.previewDelay = new Timer(PREVIEW_DELAY_MS, e -> preview());
        this.files = new FileActions(this, strokeFiles);
        this.menus = new WindowMenus(this, files, sculpting);
        previewDelay.setRepeats(false);
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);

        viewerFooter.add(gauge, BorderLayout.NORTH);
        paintBar = new PaintToolbar(new PaintController(sculpting, () -> {
            menus.sculptItem().setSelected(true);
            setSculpting(true);
        }, this::setStatus));
        // Between the gauge and the device's status line (which takes the south when devices are on).
        viewerFooter.add(paintBar, BorderLayout.CENTER);
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, titled("Sketchpad", sketchpad, null),
                titled("Mesh Viewing Pane", viewer, viewerFooter));
        split.setResizeWeight(0.48);
        split.setContinuousLayout(true);

        JPanel south = new JPanel(new BorderLayout());
        south.add(parameters, BorderLayout.CENTER);
        south.add(statusBar, BorderLayout.SOUTH);

        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(south, BorderLayout.SOUTH);
        setJMenuBar(menus.bar());

        sketchpad.setStrokeListener(new Sketchpad.StrokeListener() {
            @Override
            public void strokeFinished(SketchedStroke stroke) {
                setStatus("Building the figure from a stroke of " + stroke.pointCount() + " points...");
                builds.request(stroke, parameters.parameters());
            }

            @Override
            public void strokeRefused() {
                setStatus("One stroke at a time: File > Clear Sketchpad (Ctrl+N) to draw another, or Edit > Add Parts from the Sketchpad (Ctrl+J) to add one to the figure.");
            }
        });
        parameters.setOnChange(previewDelay::restart);
        showFigureInfo();
        setStatus("Draw a closed stroke in the sketchpad; the Mesh Viewing Pane shows " + shown.source()
                + ". Drag there to rotate, wheel to zoom.");
        pack();
        fitDefaultWidth();
        setLocationByPlatform(true);
    }

    /**
     * The packed width is the two panes' (about 1,000 pixels), where a figure's quality figures
     * take three lines of the status bar: open wider, so that they take two, when the screen has
     * room, and never wider than the screen.
     */
    private void fitDefaultWidth() {
        java.awt.Rectangle screen = getGraphicsConfiguration() == null
                ? new java.awt.Rectangle(DEFAULT_WIDTH, getHeight())
                : java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        setSize(Math.max(getWidth(), Math.min(DEFAULT_WIDTH, screen.width)), Math.min(getHeight(), screen.height));
    }

    private static JPanel titled(String title, java.awt.Component body, java.awt.Component footer) {
        JPanel p = new JPanel(new BorderLayout());
        JLabel t = new JLabel(title);
        t.setFont(t.getFont().deriveFont(Font.BOLD));
        t.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        p.add(t, BorderLayout.NORTH);
        p.add(body, BorderLayout.CENTER);
        if (footer != null) {
            JPanel f = new JPanel(new BorderLayout());
            f.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
            f.add(footer, BorderLayout.CENTER);
            p.add(f, BorderLayout.SOUTH);
        }
        return p;
    }

    // ---- sculpting ----------------------------------------------------------------------------

    void setSculpting(boolean on) {
        if (on == sculpting.active()) {
            return;
        }
        if (on) {
            if (operation != null) {
                chooseOperation(null);
            }
            try {
                undone.clear(); // sculpting changes the figure: what an Undo took away is not coming back
                sculpting.start(shown.mesh(), devices == null ? null : devices.session());
                statusBar.setFigure("sculpting " + shown.source() + ": started from " + counts(shown.mesh()));
            } catch (NonManifoldMeshException e) {
                menus.sculptItem().setSelected(false);
                setError("Only a closed figure can be sculpted: " + e.getMessage());
            }
        } else {
            ShownFigure before = shown;
            endSculpting(f -> {
                show(f, MeshBuffers.of(f.mesh(), f.cornerNormals()));
                setStatus(f.unsavedSculpture() ? "Sculpting ended; File > Save Mesh (Ctrl+S) saves the sculpted figure."
                        : f != before ? "Sculpting ended; the sculpted figure is saved."
                        : "Sculpting ended; the figure is unchanged.");
            });
        }
    }

    /**
     * Ends sculpting and hands {@code then} the figure as it stands: the sculpted one once a
     * stroke changed it (at stake when not saved), else the figure it started from, unchanged.
     */
    private void endSculpting(java.util.function.Consumer<ShownFigure> then) {
        boolean edited = sculpting.edited();
        boolean touched = edited || sculpting.touched();
        ShownFigure before = shown;
        menus.sculptItem().setSelected(false);
        sculpting.stop(m -> then.accept(touched ? new ShownFigure(m, null, sculptedName(before.source()), edited) : before));
    }

    /** The figure on screen as it stands now, sculpting ended first when it is on. */
    private void currentFigure(java.util.function.Consumer<ShownFigure> then) {
        if (sculpting.active()) {
            endSculpting(then);
        } else {
            then.accept(shown);
        }
    }

    private static String sculptedName(String source) {
        return source.startsWith("the sculpted figure") ? source : "the sculpted figure (from " + source + ")";
    }

    /**
     * Sculpt > Undo: the newest sculpting stroke, and past the first one the figure a cut, a
     * smoothing or a replacement took away.
     */
    void undo() {
        if (sculpting.active()) {
            sculpting.undo(this::undoReplacement);
        } else {
            undoReplacement();
        }
    }

    /** Sculpt > Redo: the newest sculpting stroke undone, or the figure an Undo took away. */
    void redo() {
        if (sculpting.active()) {
            sculpting.redo();
        } else {
            redoReplacement();
        }
    }

    private void undoReplacement() {
        ShownFigure back = replaced.poll();
        if (back == null) {
            setStatus(sculpting.active() ? "Nothing to undo."
                    : "Nothing to undo: strokes are undone while sculpting (Sculpt > Sculpt with the Mouse, Ctrl+M).");
            return;
        }
        currentFigure(now -> {
            undone.push(now); // nothing is lost: Redo brings it back
            swapTo(back);
            setStatus("Undid: " + back.source() + " is back (Ctrl+Shift+Z redoes, Ctrl+M sculpts it further).");
        });
    }

    private void redoReplacement() {
        ShownFigure again = undone.poll();
        if (again == null) {
            setStatus("Nothing to redo.");
            return;
        }
        currentFigure(now -> {
            replaced.push(now);
            swapTo(again);
            setStatus("Redid: " + again.source() + " is back (Ctrl+Z undoes it again).");
        });
    }

    /** Shows a figure out of the undo or redo history: no question, the one it replaces went into the other. */
    private void swapTo(ShownFigure f) {
        lastBuilt = null;
        show(f, MeshBuffers.of(f.mesh(), f.cornerNormals()), true);
    }

    /** Whether the figure on screen holds sculpting that is not saved: replacing it needs the user's word. */
    private boolean sculptureAtStake() {
        return shown.unsavedSculpture() || sculpting.active() && sculpting.edited();
    }

    /**
     * Shows {@code f} in place of the figure on screen. When that is a sculpture not saved, asks
     * first ({@code what} names the newcomer); a sculpture replaced is kept for Undo.
     *
     * @return whether {@code f} is shown (false: the user kept the sculpture)
     */
    boolean replaceFigure(ShownFigure f, MeshBuffers buffers, String what) {
        if (asking) {
            return false; // the question open decides; a second one would stack a modal dialog on it
        }
        boolean atStake = sculptureAtStake();
        if (atStake && !askToReplace(what)) {
            return false;
        }
        undone.clear(); // a new figure: what an Undo took away is not coming back
        if (sculpting.active()) {
            menus.sculptItem().setSelected(false);
            if (atStake) {
                String from = shown.source();
                shown = f; // at once, so the window's state is the newcomer's even before the sculpture arrives
                sculpting.stop(m -> {
                    replaced.push(new ShownFigure(m, null, sculptedName(from), true));
                    show(f, buffers);
                });
                return true;
            }
            sculpting.close();
            viewer.endLive(f.mesh());
        } else if (atStake) {
            replaced.push(shown);
        }
        show(f, buffers);
        return true;
    }

    private boolean askToReplace(String what) {
        String[] choices = {"Replace", "Keep the Sculpture"};
        asking = true;
        int answer;
        try {
            answer = JOptionPane.showOptionDialog(this,
                "The sculpted figure is not saved. Replace it with " + what + "?\n"
                        + "Sculpt > Undo Stroke (Ctrl+Z) brings it back afterwards.",
                "Replace the sculpted figure?", JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE, null, choices,
                choices[1]);
        } finally {
            asking = false;
        }
        return answer == 0;
    }

    /** The figure on screen was saved to a file: it is no longer at stake. */
    void figureSaved(TriangleMesh mesh) {
        if (shown.mesh() == mesh && shown.unsavedSculpture()) {
            shown = new ShownFigure(mesh, shown.cornerNormals(), shown.source(), false);
        }
    }

    /** The sculpture being sculpted was saved (Sculpt > Save Sculpted Figure); later strokes are at stake again. */
    void sculptureSaved() {
        sculpting.markSaved();
    }

    @Override
    public void dispose() {
        sculpting.close();
        super.dispose();
    }

    // ---- Teddy's operations over the view -----------------------------------------------------

    /**
     * Edit > Cut with a Stroke, Smooth with a Scribble, or ({@code null}) Turn the View: what a
     * left-drag over the Mesh Viewing Pane does. An operation ends sculpting first: it works on
     * the figure as sculpted, and its result is one step in the same undo history.
     */
    void chooseOperation(FigureOperations.Operation op) {
        if (op != null && sculpting.active()) {
            setSculpting(false);
        }
        operation = op;
        pendingBase = null;
        viewer.setPendingStroke(null);
        viewer.setPendingLoop(null);
        menus.operationChosen(op);
        if (op == null) {
            viewer.setOverlayStrokeInput(null, 0);
            setStatus("Drag in the Mesh Viewing Pane to turn the figure, wheel to zoom.");
            return;
        }
        viewer.setOverlayStrokeInput(this::overlayStroke, brush(op, shown.mesh()));
        setStatus(switch (op) {
            case CUT -> "Cut: draw a stroke across the figure; the larger part stays (Shift at the stroke's end: the smaller). "
                    + "Right-drag turns the figure; Ctrl+T ends cutting.";
            case SMOOTH -> "Smooth: scribble over a crease or a cut's rim to smooth it away. Right-drag turns the figure; "
                    + "Ctrl+T ends smoothing.";
            case EXTRUDE -> "Extrude: draw a closed loop on the figure, then the new part's silhouette from one side of it out "
                    + "and back to the other (the part seen from the side); one kept inside the loop digs a cavity. Ctrl+T ends extruding.";
        });
    }

    private static double brush(FigureOperations.Operation op, TriangleMesh figure) {
        return op == FigureOperations.Operation.SMOOTH ? FigureOperations.smoothingRadius(figure) : 0;
    }

    /** The operation chosen, or {@code null} when the left button turns the view. */
    FigureOperations.Operation operation() {
        return operation;
    }

    /** Whether a cut or a smoothing is running. */
    boolean operating() {
        return operations.busy();
    }

    private void overlayStroke(double[] px, double[] py, org.teddyx.render.CameraMatrices camera, int width, int height,
            boolean shift) {
        FigureOperations.Operation op = operation;
        if (op == null) {
            return;
        }
        if (sculpting.active() || viewer.isLive()) {
            setError("Sculpting is still ending; draw the stroke again in a moment.");
            return;
        }
        if (op == FigureOperations.Operation.EXTRUDE) {
            if (pendingBase == null) {
                pendingBase = new double[][] {px, py};
                pendingCamera = camera;
                viewer.setPendingStroke(pendingBase);
                viewer.setPendingLoop(liftedBase(shown.mesh(), pendingBase, camera, width, height));
                setStatus("Now the silhouette: from one side of the loop out to the part's tip and back to the other side, "
                        + "in this view; or turn the figure (right-drag) and draw the part as seen from the side.");
                return;
            }
            double[][] base = pendingBase;
            org.teddyx.render.CameraMatrices baseCamera = pendingCamera;
            pendingBase = null;
            viewer.setPendingStroke(null);
            viewer.setPendingLoop(null);
            setStatus("Extruding the part...");
            // In the base's view the silhouette stands for the part seen from the side; in a turned view it is that side view.
            operations.extrude(shown.mesh(), base, baseCamera, new double[][] {px, py}, camera, width, height);
            return;
        }
        setStatus(op == FigureOperations.Operation.CUT ? "Cutting the figure..." : "Smoothing the figure...");
        operations.run(op, shown.mesh(), px, py, camera, width, height, shift);
    }

    /**
     * The extrusion's base loop (pane pixels of the view {@code camera} drew) lifted onto the
     * figure's front, in the figure's frame, so the pane can keep it on the figure as the view
     * turns; {@code null} when it lies over too little of the figure (the pixels are drawn then).
     */
    private static double[] liftedBase(TriangleMesh figure, double[][] base, org.teddyx.render.CameraMatrices camera, int width,
            int height) {
        ViewFrame frame = ViewFrame.of(camera);
        double[][] b = frame.strokeInView(base[0], base[1], width, height);
        double[] onFront;
        try {
            onFront = TurnedSilhouette.lift(frame.toView(figure), b[0], b[1]);
        } catch (InvalidExtrusionException e) {
            return null;
        }
        double[] out = new double[onFront.length];
        for (int i = 0; i < out.length; i += 3) {
            System.arraycopy(frame.pointFromView(onFront[i], onFront[i + 1], onFront[i + 2]), 0, out, i, 3);
        }
        return out;
    }

    private void operationApplied(FigureOperations.Applied a) {
        if (shown.mesh() != a.before()) {
            setError("The figure changed while the operation ran; nothing was done, draw the stroke again.");
            return;
        }
        replaced.push(shown); // one step in the undo history
        undone.clear();
        lastBuilt = null;
        show(new ShownFigure(a.after(), null, "the " + a.verb() + " figure (from " + origin(shown.source()) + ")", true),
                MeshBuffers.of(a.after()), true);
        setStatus(a.status());
    }

    /**
     * Edit > Add Parts from the Sketchpad: while on, a closed stroke drawn on the pad beside the
     * figure's own adds a part to the figure at {@code depth} (Monster Mash's parts), merged into
     * one closed figure with a blended seam; off, the pad takes one stroke, as the thesis's does.
     */
    void setAddingParts(boolean on) {
        addingParts = on;
        menus.addingPartsChosen(on);
        sketchpad.setPartListener(on ? this::partStroke : null);
        setStatus(on ? "Adding parts: draw a closed stroke on the sketchpad; it joins the figure " + depthWords(partDepth)
                + " (Edit > Part Depth). Ctrl+J ends adding parts." : "The sketchpad takes one stroke again.");
    }

    /** Edit > Part Depth: where the next parts go. */
    void setPartDepth(org.teddyx.geometry.joining.JoinDepth depth) {
        partDepth = depth;
        setStatus("New parts join the figure " + depthWords(depth) + ".");
    }

    org.teddyx.geometry.joining.JoinDepth partDepth() {
        return partDepth;
    }

    boolean addingParts() {
        return addingParts;
    }

    private static String depthWords(org.teddyx.geometry.joining.JoinDepth d) {
        return switch (d.word()) {
            case "front" -> "in front of it";
            case "back" -> "behind it";
            case "through" -> "through its middle";
            default -> "moved by z " + d.word();
        };
    }

    private void partStroke(SketchedStroke s) {
        org.teddyx.geometry.joining.JoinDepth depth = partDepth;
        currentFigure(f -> {
            if (f != shown) {
                show(f, MeshBuffers.of(f.mesh(), f.cornerNormals()), true);
            }
            setStatus("Adding the part (" + s.pointCount() + " points)...");
            operations.join(f.mesh(), s, depth, () -> sketchpad.dropPart(s));
        });
    }

    /** Where an edited figure first came from: "the sample figure" of "the cut figure (from the sample figure)". */
    static String origin(String source) {
        int from = source.indexOf(" (from ");
        return from >= 0 && source.endsWith(")") ? source.substring(from + 7, source.length() - 1) : source;
    }

    // ---- the stroke and its figure ------------------------------------------------------------

    void clearSketchpad() {
        builds.cancel();
        previewDelay.stop();
        sketchpad.clear();
        lastBuilt = null;
        relabelStrokeFigure(FIGURE_OF_CLEARED_STROKE);
        setStatus("Sketchpad cleared: draw a closed stroke.");
    }

    /** The stroke that made the figure on screen is gone from the pad: the figure's label says so. */
    private void relabelStrokeFigure(String label) {
        if (shown.source().equals(FIGURE_OF_STROKE)) {
            shown = shown.relabelled(label);
            showFigureInfo();
        }
    }

    /** A parameter changed: build the stroke on the pad again, if it has been accepted. */
    private void preview() {
        SketchedStroke s = acceptedStroke();
        if (s != null) {
            setStatus("Updating the figure...");
            builds.request(s, parameters.parameters());
        }
    }

    SketchedStroke acceptedStroke() {
        return sketchpad.isLocked() ? sketchpad.stroke().orElse(null) : null;
    }

    void buildFinished(FigureBuilds.Outcome outcome) {
        if (asking) {
            // A newer build finished while the user is asked about an older one: it waits for the answer.
            deferred = outcome;
            return;
        }
        showOutcome(outcome);
        FigureBuilds.Outcome next = deferred;
        deferred = null;
        // Still wanted only if it is of the stroke and the parameters now shown ("Keep" set them back).
        if (next != null && next.parameters().equals(parameters.parameters()) && next.stroke().equals(acceptedStroke())) {
            buildFinished(next);
        }
    }

    private void showOutcome(FigureBuilds.Outcome outcome) {
        if (outcome instanceof FigureBuilds.Built b) {
            TriangleMesh m = b.result().mesh();
            if (!replaceFigure(new ShownFigure(m, null, FIGURE_OF_STROKE, false), MeshBuffers.of(m), "the figure of the stroke with "
                    + describe(b.parameters()))) {
                if (lastBuilt != null) {
                    parameters.setParameters(lastBuilt.parameters());
                }
                setStatus("Kept the sculpted figure" + (lastBuilt != null ? "; the parameters are back to its own" : "")
                        + ". Save it (File > Save Mesh, Ctrl+S) before changing the figure.");
                return;
            }
            builtShown(b);
            // The quality first: a long line wraps, but the first words are read first.
            setStatus("Figure of " + m.triangleCount() + " triangles" + b.result().qualityFigures().map(q -> ": " + q).orElse("")
                    + " (" + describe(b.parameters()) + "). Triangulate > Export to OBJ saves it.");
        } else if (outcome instanceof FigureBuilds.Rejected r) {
            lastBuilt = null;
            sketchpad.rejectStroke(r.reason().getMessage(), r.reason().where());
            relabelStrokeFigure(FIGURE_OF_PREVIOUS_STROKE);
            setError(StrokeProblem.of(r.reason().getMessage(), r.reason().where() != null).line());
        } else if (outcome instanceof FigureBuilds.Failed f) {
            lastBuilt = null;
            f.error().printStackTrace();
            sketchpad.rejectStroke("the pipeline failed on it (" + describe(f.error()) + ")", null);
            relabelStrokeFigure(FIGURE_OF_PREVIOUS_STROKE);
            setError("The pipeline failed on this stroke: " + describe(f.error()));
        }
    }

    /** {@code b}'s figure is on screen: the pad shows its stages. */
    void builtShown(FigureBuilds.Built b) {
        lastBuilt = b;
        sketchpad.showOverlays(b.result().overlays());
    }

    private static String describe(FigureParameters p) {
        return "elevation " + number(p.elevation()) + ", roundness " + p.roundness()
                + (p.faithful() ? ", thesis route" : "")
                + (p.method() == TriangulationMethod.THESIS ? ", thesis triangulation" : "");
    }

    /** A parameter as a person writes it: 1.4, not 1.4000000000000001; 1, not 1.0. */
    static String number(double v) {
        String s = String.format(Locale.ROOT, "%.3f", v);
        s = s.replaceAll("0+$", "");
        return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
    }

    /**
     * Puts {@code s} on the sketchpad as if it had been drawn, and builds its figure (File > Open
     * Stroke, and the sample stroke the window opens on). Call on the Event Dispatch Thread.
     */
    public void showStroke(SketchedStroke s, String what) {
        builds.cancel();
        lastBuilt = null;
        sketchpad.setStroke(s);
        setStatus("Showing " + what + " (" + s.pointCount() + " points); building its figure...");
        builds.request(s, parameters.parameters());
    }

    static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }

    // ---- what is on screen --------------------------------------------------------------------

    private void show(ShownFigure f, MeshBuffers buffers) {
        show(f, buffers, false);
    }

    /** Shows {@code f}; {@code inPlace}: an edit of the figure on screen, so the camera stays where it was. */
    private void show(ShownFigure f, MeshBuffers buffers, boolean inPlace) {
        shown = f;
        viewer.showFigure(f.mesh(), buffers, inPlace);
        if (operation != null) {
            viewer.setOverlayStrokeInput(this::overlayStroke, brush(operation, f.mesh())); // the brush sized to the new figure
        }
        showFigureInfo();
        if (devices != null) {
            devices.figureChanged(f.mesh());
        }
    }

    /**
     * Adds the Device menu and feels the figure with {@code initial} ({@code null}: no device
     * until the user picks one); the user's choices are remembered in {@code preference}. The
     * device is closed with the window.
     */
    public void enableDevices(org.teddyx.feel.DevicePreference preference, org.teddyx.feel.DeviceKind initial) {
        enableDevices(preference, initial, "");
    }

    /** {@link #enableDevices(org.teddyx.feel.DevicePreference, org.teddyx.feel.DeviceKind)}, the initial device opened with driver options. */
    public void enableDevices(org.teddyx.feel.DevicePreference preference, org.teddyx.feel.DeviceKind initial, String options) {
        if (devices != null) {
            throw new IllegalStateException("the devices are enabled already");
        }
        devices = new DeviceControl(this, viewer, preference);
        JMenuBar bar = getJMenuBar();
        bar.add(devices.menu(), bar.getMenuCount() - 1);
        viewerFooter.add(devices.statusLabel(), BorderLayout.SOUTH);
        addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosed(java.awt.event.WindowEvent e) {
                devices.close();
            }
        });
        revalidate();
        if (initial != null) {
            devices.choose(initial, false, options);
        }
    }

    /** The device control, or {@code null} before {@link #enableDevices}. */
    DeviceControl devices() {
        return devices;
    }

    private void showFigureInfo() {
        statusBar.setFigure(shown.source() + ": " + counts(shown.mesh()));
    }

    private static String counts(TriangleMesh m) {
        return m.vertexCount() + " vertices, " + m.triangleCount() + " triangles";
    }

    public void setStatus(String text) {
        statusBar.setStatus(text);
    }

    void setError(String text) {
        statusBar.setError(text);
    }

    /** The status bar's message. */
    public String statusText() {
        return statusBar.statusText();
    }

    /** What the status bar says of the figure on screen. */
    String figureInfo() {
        return statusBar.figureText();
    }

    StatusBar statusBar() {
        return statusBar;
    }

    /**
     * Draws the haptic cursor and its force from {@code view} ({@code null} hides it). Safe from
     * any thread: the haptics loop publishes here.
     */
    public void setCursorSnapshot(CursorSnapshot view) {
        viewer.setCursorSnapshot(view);
        SwingUtilities.invokeLater(() -> gauge.setView(view));
    }

    /** The force gauge's text. */
    String forceText() {
        return gauge.text();
    }

    public Sketchpad sketchpad() {
        return sketchpad;
    }

    public MeshViewPane viewer() {
        return viewer;
    }

    public ParameterPanel parameterPanel() {
        return parameters;
    }

    FigurePipeline pipeline() {
        return pipeline;
    }

    SculptController sculpting() {
        return sculpting;
    }

    /** The last build whose figure was shown, or {@code null}. */
    FigureBuilds.Built lastBuilt() {
        return lastBuilt;
    }

    /** The mesh on screen with its file's normals ({@code null} if computed) and where it came from. */
    ShownFigure shownFigure() {
        return shown;
    }

    /** Whether a figure build is running or waiting. */
    boolean building() {
        return builds.busy() || previewDelay.isRunning();
    }

    JCheckBoxMenuItem overlayItem(Stage s) {
        return menus.overlayItem(s);
    }

    /** The paint controls (for tests). */
    PaintToolbar paintToolbar() {
        return paintBar;
    }

    JCheckBoxMenuItem sculptItem() {
        return menus.sculptItem();
    }
}
