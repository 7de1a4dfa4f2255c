package org.teddyx.cli;

import java.awt.GraphicsEnvironment;
import java.io.PrintStream;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.teddyx.mesh.SampleFigure;
import org.teddyx.ui.FigurePipeline;
import org.teddyx.ui.StrokeFiles;
import org.teddyx.ui.TeddyWindow;

/** Opens the TeddyX window (the default when no command is given). */
final class GuiCommand implements Command {
    @Override
    public String name() {
        return "gui";
    }

    @Override
    public String synopsis() {
        return "gui";
    }

    @Override
    public String summary() {
        return "open the TeddyX window on the built-in sample figure (the default)";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        if (!args.isEmpty()) {
            throw new UsageException("gui takes no arguments, got " + args);
        }
        if (GraphicsEnvironment.isHeadless()) {
            err.println("teddyx: no display: the TeddyX window needs an X display (set DISPLAY, or run under xvfb-run);"
                    + " the command-line tools below work without one.");
            err.println();
            Main.printUsage(err);
            return FAILURE;
        }
        CountDownLatch closed = new CountDownLatch(1);
        try {
            SwingUtilities.invokeAndWait(() -> {
                TeddyWindow window = new TeddyWindow(FigurePipeline.unavailable(), StrokeFiles.unavailable(), SampleFigure.mesh());
                window.addWindowListener(new java.awt.event.WindowAdapter() {
                    @Override
                    public void windowClosed(java.awt.event.WindowEvent e) {
                        closed.countDown();
                    }
                });
                window.setVisible(true);
            });
        } catch (java.lang.reflect.InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof java.awt.AWTError || cause instanceof java.awt.HeadlessException) {
                err.println("teddyx: cannot open the display " + System.getenv("DISPLAY") + ": " + cause.getMessage());
                err.println();
                Main.printUsage(err);
                return FAILURE;
            }
            throw e;
        }
        closed.await();
        return OK;
    }
}
