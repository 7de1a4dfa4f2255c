package org.teddyx.ui;

import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.sculpt.SculptOptions;
import org.teddyx.sculpt.SculptSession;
import org.teddyx.sculpt.SculptWorker;
import org.teddyx.sculpt.SphereTool;
import org.teddyx.sculpt.ToolInput;
import org.teddyx.sculpt.ToolMode;

/**
 * The window's Sculpt menu behind the scenes: sculpting the figure on screen with the mouse
 * (mouse mode), on a {@link SculptWorker} so that the window never waits for an edit. The tool's
 * radius is a fraction of the figure's size, so one setting suits every figure.
 *
 * <p>Used on the Event Dispatch Thread; answers come back on it.
 */
final class SculptController {
    /** Tool radius as a fraction of the figure's bounding radius: the default, and the limits of Larger/Smaller. */
    static final double DEFAULT_RADIUS = 0.08;
    static final double MIN_RADIUS = 0.01;
    static final double MAX_RADIUS = 0.5;
    /** Each Larger / Smaller or Stronger / Weaker multiplies by this. */
    static final double STEP = 1.25;

    private final MeshViewPane pane;
    private final Consumer<String> status;
    private final Consumer<Throwable> failure;
    private final ToolInput mouse = new ToolInput();
    private SculptWorker worker;
    private double figureRadius = 1;
    private ToolMode mode = ToolMode.CARVE;
    private double radiusFraction = DEFAULT_RADIUS;
    private double strength = 1;

    SculptController(MeshViewPane pane, Consumer<String> status, Consumer<Throwable> failure) {
        this.pane = pane;
        this.status = status;
        this.failure = failure;
    }

    boolean active() {
        return worker != null;
    }

    /** Starts sculpting {@code figure} (a closed manifold) with the mouse. */
    void start(TriangleMesh figure) {
        if (worker != null) {
            return;
        }
        double[] b = figure.bounds();
        figureRadius = Math.sqrt((b[3] - b[0]) * (b[3] - b[0]) + (b[4] - b[1]) * (b[4] - b[1]) + (b[5] - b[2]) * (b[5] - b[2])) / 2;
        SculptSession session = new SculptSession(figure, SculptOptions.defaults(), tool(), mouse, null, pane::repaint);
        worker = new SculptWorker(session, e -> SwingUtilities.invokeLater(() -> failure.accept(e)));
        pane.showLive(session.buffers(), mouse);
        status.accept("Sculpting with the mouse: " + describe() + ". Left-drag on the figure to "
                + (mode == ToolMode.CARVE ? "carve" : "extrude") + ", right-drag to turn it.");
    }

    /** Stops sculpting; the pane shows the sculpted figure as an ordinary one, handed to {@code done}. */
    void stop(Consumer<TriangleMesh> done) {
        if (worker == null) {
            return;
        }
        SculptWorker w = worker;
        worker = null;
        w.call(SculptSession::figure).whenComplete((m, e) -> SwingUtilities.invokeLater(() -> {
            w.close();
            if (e != null) {
                failure.accept(e);
                return;
            }
            pane.endLive(m);
            done.accept(m);
        }));
    }

    void setMode(ToolMode m) {
        mode = m;
        retool();
    }

    ToolMode mode() {
        return mode;
    }

    void larger(boolean up) {
        radiusFraction = Math.max(MIN_RADIUS, Math.min(MAX_RADIUS, up ? radiusFraction * STEP : radiusFraction / STEP));
        retool();
    }

    void stronger(boolean up) {
        strength = Math.max(0.05, Math.min(SphereTool.MAX_STRENGTH, up ? strength * STEP : strength / STEP));
        retool();
    }

    void undo() {
        history(worker == null ? null : worker.undo(), "Undid a stroke.", "Nothing to undo.");
    }

    void redo() {
        history(worker == null ? null : worker.redo(), "Redid a stroke.", "Nothing to redo.");
    }

    /** The figure as sculpted so far. */
    CompletableFuture<TriangleMesh> figure() {
        return worker == null ? CompletableFuture.failedFuture(new IllegalStateException("not sculpting"))
                : worker.call(SculptSession::figure);
    }

    private void history(CompletableFuture<Boolean> done, String yes, String no) {
        if (done == null) {
            status.accept("Sculpt > Sculpt with the Mouse first.");
            return;
        }
        done.whenComplete((ok, e) -> SwingUtilities.invokeLater(() -> {
            if (e != null) {
                failure.accept(e);
            } else {
                status.accept(ok ? yes : no);
            }
        }));
    }

    private SphereTool tool() {
        return new SphereTool(mode, radiusFraction * figureRadius, strength);
    }

    private void retool() {
        if (worker != null) {
            worker.setTool(tool());
        }
        status.accept("Tool: " + describe() + ".");
    }

    private String describe() {
        return String.format(java.util.Locale.ROOT, "%s, radius %.0f %% of the figure, strength %.2f radii/s",
                mode == ToolMode.CARVE ? "carve" : "extrude", 100 * radiusFraction, strength);
    }

    /** Ends the worker without waiting for the figure (the window is closing). */
    void close() {
        if (worker != null) {
            worker.close();
            worker = null;
        }
    }
}
