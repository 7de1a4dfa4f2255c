package org.teddyx.ui;

import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.teddyx.falcon.HdalException;
import org.teddyx.feel.FeelSession;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.sculpt.SculptOptions;
import org.teddyx.sculpt.SculptSession;
import org.teddyx.sculpt.SculptWorker;
import org.teddyx.sculpt.SphereTool;
import org.teddyx.sculpt.ToolInput;
import org.teddyx.sculpt.ToolMode;
import org.teddyx.sculpt.ToolServoOp;

/**
 * The window's Sculpt menu behind the scenes: sculpting the figure on screen, on a
 * {@link SculptWorker} so that the window never waits for an edit. With a haptic device session
 * running (Device menu), its button 1 engages the tool at the cursor and the session's Collider
 * feels each refitted model; otherwise the mouse sculpts (mouse mode). The tool's radius is a
 * fraction of the figure's size, so one setting suits every figure.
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
    private ToolServoOp deviceTool;
    private FeelSession device;
    private Timer viewFollow;
    private double figureRadius = 1;
    private ToolMode mode = ToolMode.CARVE;
    private double radiusFraction = DEFAULT_RADIUS;
    private double strength = 1;
    /** The brush of paint mode ({@link PaintController}), or null while the tool carves or extrudes. */
    private org.teddyx.sculpt.PaintBrush brush;
    /** The session's surface-changing steps when its figure was last saved. */
    private long savedSteps;
    /** How long {@link #edited} waits for the worker before counting the figure as edited. */
    private static final long EDITED_WAIT_MS = 2000;

    SculptController(MeshViewPane pane, Consumer<String> status, Consumer<Throwable> failure) {
        this.pane = pane;
        this.status = status;
        this.failure = failure;
    }

    boolean active() {
        return worker != null;
    }

    /**
     * Starts sculpting {@code figure} (a closed manifold): with {@code haptics}'s device when it
     * is not null and has buttons (not the plain mouse), with the mouse otherwise.
     */
    void start(TriangleMesh figure, FeelSession haptics) {
        if (worker != null) {
            return;
        }
        double[] b = figure.bounds();
        figureRadius = org.teddyx.mesh.Vec3.length(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 2;
        boolean withDevice = haptics != null && haptics.kind() != org.teddyx.feel.DeviceKind.MOUSE;
        if (withDevice) {
            // The tool is the felt cursor: only what the cursor presses into is carved.
            radiusFraction = haptics.collider().settings().cursorRadius() / haptics.view().scale() / figureRadius;
        }
        savedSteps = 0;
        ToolInput input = withDevice ? new ToolInput() : mouse;
        SculptSession session = new SculptSession(figure, SculptOptions.defaults(), tool(), input,
                withDevice ? haptics.collider()::setModel : null, pane::repaint);
        session.setBrush(brush);
        worker = new SculptWorker(session, e -> SwingUtilities.invokeLater(() -> failure.accept(e)));
        if (withDevice) {
            device = haptics;
            haptics.setPaintTouch(brush != null); // painting is felt as a light touch with drag
            deviceTool = new ToolServoOp(haptics.loop(), haptics.view(), input);
            try {
                haptics.loop().createServoOp(deviceTool, false);
            } catch (HdalException e) {
                failure.accept(e);
            }
            // The servo op maps the device by the view of the moment; follow the viewer's turns.
            viewFollow = new Timer(33, e -> deviceTool.setView(haptics.view()));
            viewFollow.start();
            pane.showLive(session.buffers(), null);
            status.accept("Sculpting with the " + haptics.kind() + ": " + describe() + ". Hold button 1 to "
                    + (mode == ToolMode.CARVE ? "carve" : "extrude") + " where the cursor touches.");
        } else {
            pane.showLive(session.buffers(), mouse);
            pane.setToolOutline(radiusFraction * figureRadius);
            status.accept("Sculpting with the mouse: " + describe() + ". Left-drag on the figure to "
                    + (mode == ToolMode.CARVE ? "carve" : "extrude") + ", right-drag to turn it.");
        }
    }

    private void releaseDevice() {
        pane.setToolOutline(0);
        if (viewFollow != null) {
            viewFollow.stop();
            viewFollow = null;
        }
        if (deviceTool != null) {
            deviceTool.stop();
            deviceTool = null;
        }
        if (device != null) {
            device.setPaintTouch(false); // feeling the figure again: the clay's full contact
        }
        device = null;
    }

    /** Stops sculpting; the pane shows the sculpted figure as an ordinary one, handed to {@code done}. */
    void stop(Consumer<TriangleMesh> done) {
        if (worker == null) {
            return;
        }
        SculptWorker w = worker;
        worker = null;
        releaseDevice();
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

    /**
     * Paint mode with {@code b} (the tool paints where it touches, a stroke a press, in the same
     * undo history), or back to carving and extruding with null.
     */
    void setBrush(org.teddyx.sculpt.PaintBrush b) {
        brush = b;
        if (device != null) {
            device.setPaintTouch(b != null);
        }
        if (worker != null) {
            worker.call(s -> {
                s.setBrush(b);
                return null;
            });
        }
    }

    /** Half the diagonal of the figure being sculpted: what tool and brush radii are fractions of. */
    double figureRadius() {
        return figureRadius;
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

    /** Undoes the newest stroke; when there is none, runs {@code nothingLeft} (the window reaches further back). */
    void undo(Runnable nothingLeft) {
        if (worker == null) {
            nothingLeft.run();
            return;
        }
        worker.undo().whenComplete((ok, e) -> SwingUtilities.invokeLater(() -> {
            if (e != null) {
                failure.accept(e);
            } else if (ok) {
                status.accept("Undid a stroke.");
            } else {
                nothingLeft.run();
            }
        }));
    }

    /**
     * Whether a stroke has changed the surface since sculpting started or the figure was last
     * saved. Asks the worker and waits for its answer (it answers between two steps, within
     * milliseconds); a worker that does not answer in time counts as edited, so nothing is lost.
     */
    boolean edited() {
        if (worker == null) {
            return false;
        }
        try {
            return worker.call(s -> s.stats().steps()).get(EDITED_WAIT_MS, java.util.concurrent.TimeUnit.MILLISECONDS) > savedSteps;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return true;
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            return true;
        }
    }

    /**
     * Whether any stroke has changed the surface since sculpting started, saved or not (so the
     * sculpted figure, not the one it started from, is what stopping leaves on screen).
     */
    boolean touched() {
        if (worker == null) {
            return false;
        }
        try {
            return worker.call(s -> s.stats().steps()).get(EDITED_WAIT_MS, java.util.concurrent.TimeUnit.MILLISECONDS) > 0;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return true;
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            return true;
        }
    }

    /** The figure as sculpted so far was saved: only later strokes are at stake. */
    void markSaved() {
        if (worker != null) {
            worker.call(s -> s.stats().steps()).thenAccept(n -> SwingUtilities.invokeLater(() -> savedSteps = n));
        }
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

    /** The device session sculpting goes through, or null (mouse mode). */
    FeelSession device() {
        return device;
    }

    private void retool() {
        if (worker != null) {
            worker.setTool(tool());
            if (device == null) {
                pane.setToolOutline(radiusFraction * figureRadius);
            }
        }
        status.accept("Tool: " + describe() + ".");
    }

    private String describe() {
        return String.format(java.util.Locale.ROOT, "%s, radius %.0f %% of the figure, strength %.2f radii/s",
                mode == ToolMode.CARVE ? "carve" : "extrude", 100 * radiusFraction, strength);
    }

    /** Ends the worker without waiting for the figure (the window is closing). */
    void close() {
        releaseDevice();
        if (worker != null) {
            worker.close();
            worker = null;
        }
    }
}
