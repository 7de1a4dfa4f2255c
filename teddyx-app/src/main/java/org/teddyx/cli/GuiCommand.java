package org.teddyx.cli;

import java.awt.GraphicsEnvironment;
import java.io.PrintStream;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.teddyx.falcon.HDAL;
import org.teddyx.feel.DeviceKind;
import org.teddyx.feel.DevicePreference;
import org.teddyx.io.InputFile;
import org.teddyx.io.InputFileException;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.SampleFigure;
import org.teddyx.ui.FigureParameters;
import org.teddyx.ui.JsonStrokeFiles;
import org.teddyx.ui.SketchedStroke;
import org.teddyx.ui.StrokeToFigure;
import org.teddyx.ui.TeddyWindow;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/** Opens the TeddyX window (the default when no command is given). */
@CommandLine.Command(name = "gui", description = "open the TeddyX window (the default); --faithful: the thesis's figure (no beautification);"
        + " --device: feel the figure with that device, or none (remembered; otherwise the last one chosen, none included, or a Falcon"
        + " when one is plugged in); --firmware FILE for a Falcon")
final class GuiCommand implements Command {
    @Option(names = "--faithful", description = "open with the thesis's parameters: no beautification")
    private boolean faithful;

    @Option(names = "--device", paramLabel = "falcon|simulated|spacemouse|mouse|none",
            description = "the device to feel the figure with, or none; a device's options follow a colon (falcon:index=1, simulated:replay=FILE)")
    private String device;

    @Option(names = "--firmware", paramLabel = "FILE", description = "the firmware to load into a Falcon that has none running")
    private Path firmware;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        FigureParameters parameters = faithful ? FigureParameters.thesis() : FigureParameters.defaults();
        String deviceName = deviceName();
        boolean askedNone = DevicePreference.NONE.equals(deviceName);
        DeviceKind asked;
        try {
            asked = deviceName == null || askedNone ? null : DeviceKind.parse(deviceName);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage() + ", or none");
        }
        String options = deviceName != null && deviceName.contains(":") ? deviceName.substring(deviceName.indexOf(':') + 1) : "";
        if (GraphicsEnvironment.isHeadless()) {
            err.println("teddyx: no display: the TeddyX window needs an X display (set DISPLAY, or run under xvfb-run);"
                    + " the command-line tools below work without one.");
            err.println();
            Main.printUsage(err);
            return FAILURE;
        }
        CountDownLatch closed = new CountDownLatch(1);
        TriangleMesh opening = SampleFigure.mesh(parameters.figureOptions()); // off the Event Dispatch Thread
        try {
            SwingUtilities.invokeAndWait(() -> {
                TeddyWindow window = new TeddyWindow(new StrokeToFigure(), new JsonStrokeFiles(), opening);
                window.parameterPanel().setParameters(parameters);
                DevicePreference preference = DevicePreference.user();
                if (asked != null || askedNone) {
                    try {
                        preference.save(asked);
                    } catch (java.io.IOException e) {
                        err.println("teddyx: cannot remember the device in " + preference.file() + ": " + e.getMessage());
                    }
                }
                DeviceKind initial = initialDevice(asked, askedNone, preference, () -> HDAL.hdlCountDevices() > 0);
                window.enableDevices(preference, initial, asked != null ? options : "");
                window.addWindowListener(new java.awt.event.WindowAdapter() {
                    @Override
                    public void windowClosed(java.awt.event.WindowEvent e) {
                        closed.countDown();
                    }
                });
                window.setVisible(true);
                // Open on the sample stroke already inflated: the pad shows it and its stages.
                java.awt.Dimension pad = window.sketchpad().getSize();
                if (pad.width < 50 || pad.height < 50) {
                    pad = window.sketchpad().getPreferredSize();
                }
                window.showStroke(sampleStroke().fittedTo(pad.width, pad.height, 0.08),
                        "the sample stroke '" + SampleFigure.SAMPLE + "'");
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

    /**
     * The device the window opens with: the one asked for on the command line ({@code none}
     * included), else the one chosen last, else a Falcon if one is plugged in. No device chosen
     * last time stays no device: the Falcon is looked for only when nothing was ever chosen.
     */
    static DeviceKind initialDevice(DeviceKind asked, boolean askedNone, DevicePreference preference,
                                    java.util.function.BooleanSupplier falconPlugged) {
        if (asked != null || askedNone || preference.choseNone()) {
            return asked;
        }
        return preference.load().orElseGet(() -> falconPlugged.getAsBoolean() ? DeviceKind.FALCON : null);
    }

    /**
     * The device to open: {@code --device NAME}, and {@code --firmware FILE} (which implies the
     * Falcon) adds the firmware to load when the Falcon has none running.
     */
    String deviceName() throws UsageException {
        if (device != null) {
            requireReadableReplay(device);
        }
        if (firmware != null) {
            if (device != null && !device.startsWith("falcon")) {
                throw new UsageException("--firmware is for a Falcon, not for --device " + Quoted.of(device));
            }
            requireReadable("--firmware", firmware.toString());
            String base = device != null ? device : "falcon";
            return base + (base.contains(":") ? "," : ":") + "firmware=" + firmware.toAbsolutePath();
        }
        return device;
    }

    /** The native library reads a replayed trajectory ({@code simulated:replay=FILE}); check it here, in one line. */
    private static void requireReadableReplay(String device) throws UsageException {
        int colon = device.indexOf(':');
        if (colon < 0) {
            return;
        }
        for (String option : device.substring(colon + 1).split(",")) {
            if (option.startsWith("replay=")) {
                requireReadable("--device " + device.substring(0, colon) + ":replay", option.substring("replay=".length()));
            }
        }
    }

    private static void requireReadable(String option, String file) throws UsageException {
        try {
            InputFile.requireReadable(Path.of(file));
        } catch (InputFileException e) {
            throw new UsageException(option + " " + e.getMessage());
        } catch (InvalidPathException e) {
            throw new UsageException(option + " " + Quoted.of(file) + ": not a file name");
        }
    }

    private static SketchedStroke sampleStroke() {
        return SketchedStroke.of(SampleFigure.stroke());
    }
}
