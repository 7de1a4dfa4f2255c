package org.teddyx.ui;

import java.util.Locale;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.teddyx.geometry.cutting.Cut;
import org.teddyx.geometry.cutting.CutSide;
import org.teddyx.geometry.cutting.Cutting;
import org.teddyx.geometry.cutting.InvalidCutException;
import org.teddyx.geometry.extrusion.Digging;
import org.teddyx.geometry.extrusion.Extruded;
import org.teddyx.geometry.extrusion.Extrusion;
import org.teddyx.geometry.extrusion.TurnedSilhouette;
import org.teddyx.geometry.joining.Join;
import org.teddyx.geometry.joining.JoinDepth;
import org.teddyx.geometry.joining.Joining;
import org.teddyx.geometry.joining.NewPart;
import org.teddyx.geometry.scribble.ScribbleSmoothing;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;
import org.teddyx.render.CameraMatrices;
import org.teddyx.render.ViewFrame;

/**
 * Teddy's operations drawn over the Mesh Viewing Pane (Igarashi et al. 1999, Section 4.3): a
 * stroke across the figure cuts it, a scribble over it smooths it. The stroke is taken in the
 * view's frame ({@link ViewFrame}, the view orthographic while an operation is chosen), the
 * geometry layer's {@link Cutting} or {@link ScribbleSmoothing} runs there off the Event
 * Dispatch Thread, and the result comes back in the figure's own frame. One operation runs at a
 * time; a stroke drawn meanwhile is refused with a line, not queued.
 */
final class FigureOperations {
    /** What a stroke over the view does. */
    enum Operation {
        CUT("Cut with a Stroke"),
        SMOOTH("Smooth with a Scribble"),
        /** Two strokes: a closed base loop on the surface, then the new part's silhouette. */
        EXTRUDE("Extrude with Two Strokes");

        private final String title;

        Operation(String title) {
            this.title = title;
        }

        String title() {
            return title;
        }
    }

    /**
     * An operation's outcome: the figure it worked on, the figure it made (in the figure's frame)
     * and what to tell the user.
     */
    record Applied(TriangleMesh before, TriangleMesh after, String status, String verb) {}

    private final Consumer<Applied> applied;
    private final Consumer<String> refused;
    private boolean running;

    /** Both consumers are called on the Event Dispatch Thread. */
    FigureOperations(Consumer<Applied> applied, Consumer<String> refused) {
        this.applied = applied;
        this.refused = refused;
    }

    /** Whether an operation is running. */
    boolean busy() {
        return running;
    }

    /** The brush radius of the smoothing scribble on {@code figure}: a share of its size, as the command's default. */
    static double smoothingRadius(TriangleMesh figure) {
        double[] b = figure.bounds();
        return ScribbleSmoothing.DEFAULT_RADIUS_SHARE * Vec3.length(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
    }

    /**
     * Runs {@code op} on {@code figure} with a stroke drawn over the view that {@code camera}
     * drew ({@code px}, {@code py} in pane pixels); {@code shift}: a cut keeps the smaller part.
     * Call on the Event Dispatch Thread.
     */
    void run(Operation op, TriangleMesh figure, double[] px, double[] py, CameraMatrices camera, int width, int height,
            boolean shift) {
        submit(op == Operation.CUT ? "Cut refused: " : "Smoothing refused: ", () -> apply(op, figure, px, py, camera, width, height, shift),
                () -> { });
    }

    /**
     * Teddy's extrusion over the view: {@code base} (a closed loop drawn over the figure in the
     * view {@code baseCamera} drew) and {@code silhouette} (from one side of it out and back, in
     * the view {@code camera} drew), both in pane pixels. Drawn in the loop's own view, a
     * silhouette that stays inside the loop digs a cavity instead (Teddy's digging); drawn after
     * turning the figure, it is the part seen from the side ({@link TurnedSilhouette}). Call on
     * the Event Dispatch Thread.
     */
    void extrude(TriangleMesh figure, double[][] base, CameraMatrices baseCamera, double[][] silhouette, CameraMatrices camera,
            int width, int height) {
        submit("Extrusion refused: ", () -> extruded(figure, base, baseCamera, silhouette, camera, width, height), () -> { });
    }

    /**
     * How far, in degrees, the view may turn between the loop and the silhouette and still be the
     * loop's own view: a hand on the mouse turns it a little without meaning to.
     */
    static final double SAME_VIEW_DEGREES = 10;

    /** The extrusion (or the digging) itself, with no window involved: in the loop's view's frame, as the cut. */
    static Applied extruded(TriangleMesh figure, double[][] base, CameraMatrices baseCamera, double[][] silhouette, CameraMatrices camera,
            int width, int height) {
        ViewFrame frame = ViewFrame.of(baseCamera);
        double[][] b = frame.strokeInView(base[0], base[1], width, height);
        TriangleMesh seen = frame.toView(figure);
        double[] sx, sy;
        boolean dig;
        double[] sight = sightIn(frame, camera, width, height);
        if (sight[2] < -Math.cos(Math.toRadians(SAME_VIEW_DEGREES))) {
            double[][] s = frame.strokeInView(silhouette[0], silhouette[1], width, height);
            sx = s[0];
            sy = s[1];
            dig = Digging.goesInward(b[0], b[1], sx, sy);
        } else {
            // Each pixel's line of sight in the turned view, where it leaves the near plane, in the loop's frame.
            double[] points = new double[3 * silhouette[0].length];
            for (int i = 0; i < silhouette[0].length; i++) {
                double[] ray = camera.ray(silhouette[0][i] + 0.5, height - silhouette[1][i] - 0.5, width, height);
                System.arraycopy(frame.pointToView(ray[0], ray[1], ray[2]), 0, points, 3 * i, 3);
            }
            TurnedSilhouette.Reading r = TurnedSilhouette.read(seen, b[0], b[1], points, sight);
            sx = r.xs();
            sy = r.ys();
            dig = r.inward();
        }
        Extruded e = dig ? Digging.dig(seen, b[0], b[1], sx, sy, false) : Extrusion.extrude(seen, b[0], b[1], sx, sy, false);
        TriangleMesh after = frame.fromView(e.mesh());
        double grown = 100 * (MeshQuality.volume(after) / MeshQuality.volume(figure) - 1);
        return new Applied(figure, after, String.format(Locale.ROOT,
                "%s of %d triangles from a rim of %d vertices, the volume %+.1f %%. Ctrl+Z undoes it.",
                dig ? "Dug a cavity" : "Extruded a part", e.newTriangles(), e.rimVertices(), grown), dig ? "dug" : "extruded");
    }

    /** The line of sight of the view {@code camera} drew, as a unit direction in {@code frame}. */
    private static double[] sightIn(ViewFrame frame, CameraMatrices camera, int width, int height) {
        double[] ray = camera.ray(0.5 * width, 0.5 * height, width, height);
        return frame.directionToView(ray[3], ray[4], ray[5]);
    }

    /**
     * Adds the part a closed stroke drawn on the sketchpad makes to {@code figure}, at
     * {@code depth} (Edit > Add Parts from the Sketchpad); {@code whenRefused} runs after a
     * refusal. Call on the Event Dispatch Thread.
     */
    void join(TriangleMesh figure, SketchedStroke stroke, JoinDepth depth, Runnable whenRefused) {
        submit("The part was not added: ", () -> joined(figure, stroke, depth), whenRefused);
    }

    /** Runs {@code work} off the Event Dispatch Thread, unless one runs already; {@code whenRefused} after any refusal. */
    private void submit(String refusal, java.util.function.Supplier<Applied> work, Runnable whenRefused) {
        if (running) {
            refused.accept("The last operation is still running; draw again when it is done.");
            whenRefused.run();
            return;
        }
        running = true;
        new SwingWorker<Applied, Void>() {
            @Override
            protected Applied doInBackground() {
                return work.get();
            }

            @Override
            protected void done() {
                running = false;
                try {
                    applied.accept(get());
                } catch (java.util.concurrent.ExecutionException e) {
                    refused.accept(refusal + TeddyWindow.describe(e.getCause()));
                    whenRefused.run();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    /**
     * The joining itself, with no window involved: the stroke, drawn on the pad as the figure's
     * own stroke was, makes its part where the pipeline puts that stroke's figure.
     */
    static Applied joined(TriangleMesh figure, SketchedStroke stroke, JoinDepth depth) {
        TriangleMesh part = NewPart.ofSketch(stroke.stroke(), -1);
        Join join = Joining.join(figure, part, depth, Joining.defaultBlend(figure));
        double grown = 100 * (MeshQuality.volume(join.mesh()) / MeshQuality.volume(figure) - 1);
        return new Applied(figure, join.mesh(), String.format(Locale.ROOT,
                "Added a part %s: %d triangles, the volume %+.0f %%. Ctrl+Z undoes it.", depth.word().equals("front") ? "in front"
                        : depth.word().equals("back") ? "behind" : depth.word(), join.mesh().triangleCount(), grown), "joined");
    }

    /**
     * The operation itself, with no window involved: {@code figure} moved into the view's frame,
     * cut or smoothed there along the stroke, and moved back.
     *
     * @throws InvalidCutException or {@link IllegalArgumentException} with a one-line reason when
     * the stroke misses the figure, crosses itself or leaves nothing
     */
    static Applied apply(Operation op, TriangleMesh figure, double[] px, double[] py, CameraMatrices camera, int width,
            int height, boolean shift) {
        if (op == Operation.EXTRUDE) {
            throw new IllegalArgumentException("an extrusion takes two strokes");
        }
        ViewFrame frame = ViewFrame.of(camera);
        double[][] stroke = frame.strokeInView(px, py, width, height);
        TriangleMesh seen = frame.toView(figure);
        if (op == Operation.SMOOTH) {
            ScribbleSmoothing.Smoothed s = ScribbleSmoothing.smooth(seen, stroke[0], stroke[1], smoothingRadius(figure),
                    ScribbleSmoothing.DEFAULT_ROUNDS);
            return new Applied(figure, frame.fromView(s.mesh()), "Smoothed " + s.vertices()
                    + " vertices under the scribble. Ctrl+Z undoes it.", "smoothed");
        }
        double whole = MeshQuality.volume(figure);
        Cut right = Cutting.cut(seen, stroke[0], stroke[1], CutSide.RIGHT);
        boolean rightIsLarger = MeshQuality.volume(right.mesh()) >= whole / 2;
        Cut kept = rightIsLarger != shift ? right : Cutting.cut(seen, stroke[0], stroke[1], CutSide.LEFT);
        TriangleMesh after = frame.fromView(kept.mesh());
        double share = 100 * MeshQuality.volume(after) / whole;
        return new Applied(figure, after, String.format(Locale.ROOT,
                "Cut: kept the %s part (%.0f %% of the volume, %d triangles, %d cut face%s%s). Ctrl+Z undoes it%s.",
                shift ? "smaller" : "larger", share, after.triangleCount(), kept.faces(), kept.faces() == 1 ? "" : "s",
                kept.rounded() ? "" : ", its rim " + kept.sharpNote(),
                shift ? "" : "; Shift at the stroke's end keeps the smaller part"), "cut");
    }
}
