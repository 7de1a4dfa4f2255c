package org.teddyx.sculpt;

import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.Function;

/**
 * Runs a {@link SculptSession} on a thread of its own, so that neither the servo thread nor the
 * user interface ever waits for an edit: the servo thread hands over the tool through the
 * {@link ToolInput} and picks up new haptic models at tick boundaries; the user interface asks
 * for undo, redo, the figure or a new tool through {@link #call}, answered by a future.
 *
 * <p>Steps run at most every {@link #STEP_NANOS} while the tool is engaged, and never busy the
 * worker more than half the time (a step that took 8 ms waits 8 ms before the next); while the
 * tool is not engaged, the worker looks at the input every {@link #IDLE_POLL_NANOS}.
 */
public final class SculptWorker implements AutoCloseable {
    /** 200 steps a second at most: smooth strokes, and a core left for everything else on two. */
    public static final long STEP_NANOS = 5_000_000;
    /** How often an idle worker looks whether the tool was engaged. */
    public static final long IDLE_POLL_NANOS = 2_000_000;

    private final SculptSession session;
    private final BlockingQueue<Runnable> tasks = new LinkedBlockingQueue<>();
    private final Consumer<Throwable> errors;
    private final Thread thread;
    private volatile boolean closed;

    /** @param errors told of anything a step threw (the stroke is ended, the worker goes on) */
    public SculptWorker(SculptSession session, Consumer<Throwable> errors) {
        this.session = session;
        this.errors = errors;
        this.thread = new Thread(this::run, "teddyx-sculpt");
        thread.setDaemon(true);
        thread.start();
    }

    /** Runs {@code task} on the worker between two steps. */
    public <T> CompletableFuture<T> call(Function<SculptSession, T> task) {
        CompletableFuture<T> result = new CompletableFuture<>();
        if (closed) {
            result.completeExceptionally(new IllegalStateException("the sculpting worker is closed"));
            return result;
        }
        tasks.add(() -> {
            try {
                result.complete(task.apply(session));
            } catch (RuntimeException | Error e) {
                result.completeExceptionally(e);
            }
        });
        return result;
    }

    public CompletableFuture<Boolean> undo() {
        return call(SculptSession::undo);
    }

    public CompletableFuture<Boolean> redo() {
        return call(SculptSession::redo);
    }

    public CompletableFuture<Void> setTool(SphereTool tool) {
        return call(s -> {
            s.setTool(tool);
            return null;
        });
    }

    private void run() {
        long next = System.nanoTime();
        while (!closed) {
            try {
                long now = System.nanoTime();
                boolean worked = false;
                if (now - next >= 0) {
                    worked = session.step(now);
                    // At most half a core: on two cores the other half is the servo thread's.
                    long took = System.nanoTime() - now;
                    next = now + (worked ? Math.max(STEP_NANOS, 2 * took) : IDLE_POLL_NANOS);
                }
                Runnable task = tasks.poll(Math.max(0, next - System.nanoTime()), TimeUnit.NANOSECONDS);
                while (task != null) {
                    task.run();
                    task = tasks.poll();
                }
            } catch (InterruptedException e) {
                return;
            } catch (RuntimeException | Error e) {
                session.sculpture().endStroke();
                errors.accept(e);
            }
        }
    }

    /** Stops the worker, ending a stroke in progress; waits for it. */
    @Override
    public void close() {
        closed = true;
        thread.interrupt();
        try {
            thread.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        session.sculpture().endStroke();
        for (Runnable r = tasks.poll(); r != null; r = tasks.poll()) {
            r.run(); // answer what was asked before closing, rather than leave futures hanging
        }
    }
}
