package org.teddyx.ui;

import java.util.concurrent.ExecutionException;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;

/**
 * Runs the pipeline for the sketchpad's stroke off the Event Dispatch Thread, one build at a
 * time, and tells the window of the outcome of the newest request only: while a build runs,
 * further requests (a parameter dragged through many values) collapse into one that starts when
 * it ends, and the running build's outcome, now stale, is dropped.
 * Every method must be called on the Event Dispatch Thread; the listener is called there too.
 */
final class FigureBuilds {
    /** How a build ended. */
    sealed interface Outcome permits Built, Rejected, Failed {
        SketchedStroke stroke();

        FigureParameters parameters();
    }

    record Built(SketchedStroke stroke, FigureParameters parameters, FigureResult result) implements Outcome { }

    record Rejected(SketchedStroke stroke, FigureParameters parameters, InvalidStrokeException reason) implements Outcome { }

    record Failed(SketchedStroke stroke, FigureParameters parameters, Throwable error) implements Outcome { }

    interface Listener {
        /** Called on the Event Dispatch Thread with the outcome of the newest request. */
        void finished(Outcome outcome);
    }

    private record Request(long generation, SketchedStroke stroke, FigureParameters parameters) { }

    private final FigurePipeline pipeline;
    private final Listener listener;
    private long generation;
    private Request pending;
    private SwingWorker<Outcome, Void> running;

    FigureBuilds(FigurePipeline pipeline, Listener listener) {
        this.pipeline = pipeline;
        this.listener = listener;
    }

    /** Asks for a build of {@code stroke} with {@code parameters}; supersedes every earlier request. */
    void request(SketchedStroke stroke, FigureParameters parameters) {
        requireEdt();
        pending = new Request(++generation, stroke, parameters);
        if (running == null) {
            startPending();
        }
    }

    /** Forgets every request: the outcome of a build still running is dropped (File > Clear Sketchpad). */
    void cancel() {
        requireEdt();
        generation++;
        pending = null;
    }

    /** Whether a build is running or waiting to. */
    boolean busy() {
        requireEdt();
        return running != null || pending != null;
    }

    /** Runs the pipeline on the calling thread and sorts its ending into an outcome. */
    static Outcome run(FigurePipeline pipeline, SketchedStroke stroke, FigureParameters parameters) {
        try {
            return new Built(stroke, parameters, pipeline.build(stroke, parameters));
        } catch (InvalidStrokeException e) {
            return new Rejected(stroke, parameters, e);
        } catch (RuntimeException | Error e) {
            return new Failed(stroke, parameters, e);
        }
    }

    private void startPending() {
        Request r = pending;
        pending = null;
        SwingWorker<Outcome, Void> worker = new SwingWorker<>() {
            @Override
            protected Outcome doInBackground() {
                return FigureBuilds.run(pipeline, r.stroke(), r.parameters());
            }

            @Override
            protected void done() {
                running = null;
                Outcome outcome;
                try {
                    outcome = get();
                } catch (InterruptedException | ExecutionException e) {
                    outcome = new Failed(r.stroke(), r.parameters(), e);
                }
                if (r.generation() == generation) {
                    listener.finished(outcome);
                }
                if (pending != null) {
                    startPending();
                }
            }
        };
        running = worker;
        worker.execute();
    }

    private static void requireEdt() {
        if (!SwingUtilities.isEventDispatchThread()) {
            throw new IllegalStateException("figure builds are requested on the Event Dispatch Thread");
        }
    }
}
