package org.teddyx.cli;

import java.awt.GraphicsEnvironment;
import java.io.PrintStream;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.teddyx.falcon.HDAL;
import org.teddyx.feel.DeviceKind;
import org.teddyx.feel.DevicePreference;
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
        return "gui [--device falcon|simulated|spacemouse|mouse]";
    }

    @Override
    public String summary() {
        return "open the TeddyX window on the built-in sample figure (the default); --device: feel it with that device"
                + " (remembered; otherwise the last one chosen, or a Falcon when one is plugged in)";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        DeviceKind asked = null;
        for (int i = 0; i < args.size(); i++) {
            if (!args.get(i).equals("--device")) {
                throw new UsageException("unexpected argument '" + args.get(i) + "'");
            }
            if (++i >= args.size()) {
                throw new UsageException("--device needs a value");
            }
            try {
                asked = DeviceKind.parse(args.get(i));
            } catch (IllegalArgumentException e) {
                throw new UsageException(e.getMessage());
            }
        }
        DeviceKind chosen = asked;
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
                DevicePreference preference = DevicePreference.user();
                if (chosen != null) {
                    try {
                        preference.save(chosen);
                    } catch (java.io.IOException e) {
                        err.println("teddyx: cannot remember the device in " + preference.file() + ": " + e.getMessage());
                    }
                }
                window.enableDevices(preference, chosen != null ? chosen : preference.load().orElse(
                        HDAL.hdlCountDevices() > 0 ? DeviceKind.FALCON : null));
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
