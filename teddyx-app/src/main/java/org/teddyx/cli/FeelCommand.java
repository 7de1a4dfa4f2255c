package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.teddyx.falcon.HdalException;
import org.teddyx.falcon.HdalExtensions;
import org.teddyx.falcon.ServoStats;
import org.teddyx.feel.DeviceKind;
import org.teddyx.feel.DeviceReadiness;
import org.teddyx.feel.FeelSession;
import org.teddyx.feel.FeelSnapshot;
import org.teddyx.feel.SessionRecording;
import org.teddyx.feel.TouchPath;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.haptics.ForceModel;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshFiles;
import org.teddyx.mesh.io.MeshFormatException;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx feel MESH|STROKE --device simulated [--seconds N] [--record FILE.csv]}: the
 * app's haptic loop without a window, on an OBJ mesh or a stroke's inflated figure (made from the
 * exact CDT or, with {@code --method thesis}, the thesis's approximate one). The simulated
 * Falcon replays a path that touches the figure
 * (approach along -z, press in, slide across, retract); a real device is moved by the user's hand.
 * Prints the achieved servo rate and the force statistics; {@code --record} keeps every tick.
 */
@CommandLine.Command(name = "feel", description = "feel a figure without a window: the servo loop drives the device along a path that"
        + " touches it; prints the rate and the force statistics; --method: the triangulation a STROKE's figure is made from")
final class FeelCommand implements Command {
    /** How deep the path presses the cursor in, as a fraction of its radius. */
    static final double PRESS_FRACTION = 0.6; // also the paint command's press

    @Parameters(paramLabel = "MESH.obj|MESH.ply|MESH.stl|STROKE", description = "a mesh, felt as it is, or a stroke file, inflated")
    @WhenMissing("name the figure: an OBJ mesh or a stroke file")
    private Path input;

    @Option(names = "--device", paramLabel = "simulated|falcon|spacemouse",
            description = "the device (default simulated: it replays a path that touches the figure)")
    private DeviceKind kind = DeviceKind.SIMULATED;

    @Option(names = "--seconds", paramLabel = "N", converter = OptionValues.FeelSeconds.class, description = "how long to feel")
    private double seconds = 5;

    @Option(names = "--record", paramLabel = "FILE.csv", description = "write t,x,y,z,fx,fy,fz of every tick")
    private Path record;

    @Option(names = "--model", paramLabel = "thesis|naive|proxy", description = "the force model (default thesis)")
    private ForceModel model = ForceModel.THESIS;

    @Option(names = "--unhomed", description = "the simulated Falcon starts unhomed: the path begins with the homing gesture")
    private boolean unhomed;

    @Option(names = "--method", paramLabel = "thesis|exact", description = "the CDT a STROKE's figure is made from (default exact)")
    private TriangulationMethod method;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        if (kind == DeviceKind.MOUSE) {
            throw new UsageException("the mouse moves the cursor in the window: ./teddyx gui --device mouse");
        }
        if (unhomed && kind != DeviceKind.SIMULATED) {
            throw new UsageException("--unhomed is for the simulated Falcon (a real one says itself whether it is homed)");
        }
        String name = input.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean obj = name.endsWith(".obj") || name.endsWith(".ply") || name.endsWith(".stl");
        if (obj && method != null) {
            throw new UsageException("--method is for a stroke: a mesh is felt as it is");
        }
        if (record != null) {
            AtomicFile.check(record); // now, not after the session: a recording that cannot be written is refused before it is made
        }
        TriangleMesh mesh;
        try {
            if (obj) {
                mesh = MeshFiles.read(input).mesh();
            } else {
                // A stroke: the whole pipeline makes its figure, with the default parameters but the triangulation.
                FigureOptions options = FigureOptions.DEFAULT.withMethod(method == null ? TriangulationMethod.EXACT : method);
                mesh = TeddyPipeline.ofPolygon(StrokeInput.load(input, true, -1), options).mesh();
            }
        } catch (InvalidStrokeException e) {
            err.println("teddyx feel: " + e.getMessage());
            return BAD_INPUT;
        } catch (MeshFormatException e) {
            err.println("teddyx feel: " + e.getMessage());
            return BAD_INPUT;
        }
        if (mesh.triangleCount() == 0) {
            err.println("teddyx feel: " + input + ": the mesh has no triangles to feel");
            return BAD_INPUT;
        }
        return new Run(mesh, input, kind, seconds, record, model, unhomed, out, err).go();
    }

    /** One headless session, start to end. */
    private record Run(TriangleMesh mesh, Path input, DeviceKind kind, double seconds, Path record, ForceModel model,
                       boolean unhomed, PrintStream out, PrintStream err) {
        int go() throws Exception {
            Path track = null;
            try {
                FeelSession session;
                TouchPath path = null;
                double total = seconds;
                if (kind == DeviceKind.SIMULATED) {
                    ViewTransform view = ViewTransform.fit(mesh.bounds(), org.teddyx.falcon.DeviceCapabilities.NOVINT_FALCON,
                            new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, FeelSession.FIT_MARGIN);
                    double radius = org.teddyx.haptics.HapticSettings.DEFAULT_CURSOR_RADIUS;
                    try {
                        path = TouchPath.plan(mesh, view, org.teddyx.falcon.DeviceCapabilities.NOVINT_FALCON.workspace(), radius,
                                PRESS_FRACTION * radius, seconds, unhomed);
                    } catch (IllegalArgumentException e) {
                        err.println("teddyx feel: " + input + ": " + e.getMessage());
                        return BAD_INPUT;
                    }
                    total = path.seconds();
                    track = Files.createTempFile("teddyx-feel-path", ".txt");
                    track.toFile().deleteOnExit(); // also when Ctrl-C ends the session
                    path.writeTrajectory(track);
                }
                SessionRecording recording = record == null ? null : new SessionRecording((int) Math.ceil((total + 2) * 1100));
                session = open(track, recording);
                if (session == null) {
                    return FAILURE;
                }
                try {
                    return feel(session, path, total, recording);
                } finally {
                    session.close();
                }
            } finally {
                if (track != null) {
                    Files.deleteIfExists(track);
                }
            }
        }

        private FeelSession open(Path track, SessionRecording recording) {
            String options = track == null ? "" : (unhomed ? "homed=0," : "") + "replay=" + track;
            try {
                return FeelSession.open(kind, options, model, recording);
            } catch (HdalException e) {
                err.println("teddyx feel: no " + kind.title() + " (" + e.getMessage() + "); nothing to feel with."
                        + " Try --device simulated.");
                return null;
            }
        }

        private int feel(FeelSession session, TouchPath path, double total, SessionRecording recording) throws Exception {
            session.setFigure(mesh); // before the servo loop starts: the path's clock starts with its first tick
            double[] b = mesh.bounds();
            out.printf(Locale.ROOT, "feel: %s, %d triangles, on the %s (%s force model); 1 figure unit = %.2f mm of the device%n",
                    input.getFileName(), mesh.triangleCount(), session.loop().capabilities().model(), model.word(),
                    1000 * session.view().scale());
            if (path != null) {
                out.printf(Locale.ROOT, "path: %s down -z to touch the figure at (%.1f, %.1f, %.1f) mm, press %.1f mm, slide %.1f mm"
                                + " either way across it, retract; %.1f s%n",
                        unhomed ? "homing gesture, then" : "from the top,", 1000 * path.touch()[0], 1000 * path.touch()[1],
                        1000 * path.touch()[2], 1000 * PRESS_FRACTION * org.teddyx.haptics.HapticSettings.DEFAULT_CURSOR_RADIUS,
                        1000 * path.slideHalfWidth(), total);
            } else {
                out.printf(Locale.ROOT, "move the %s to touch the figure (bounds %.3g..%.3g); running %.1f s%n", kind.title(),
                        b[0], b[3], total);
            }
            boolean nativeLoop = kind.isNative();
            if (nativeLoop) {
                HdalExtensions.resetServoStats();
            }
            session.start();
            long t0 = System.nanoTime();
            long end = t0 + (long) (total * 1e9) + 100_000_000L;
            DeviceReadiness shown = null;
            while (System.nanoTime() < end) {
                FeelSnapshot tick = session.snapshot();
                DeviceReadiness r = tick == null ? null : tick.readiness();
                if (r != null && !r.equals(shown)) {
                    out.printf(Locale.ROOT, r.ready() ? "device ready at %.2f s%n" : "device not ready at %.2f s: %s%n",
                            tick.seconds(), r.prompt());
                    shown = r;
                }
                Thread.sleep(5);
            }
            double wall = (System.nanoTime() - t0) * 1e-9;
            ServoStats stats = nativeLoop ? HdalExtensions.servoStats() : null;
            session.close();
            FeelSnapshot s = session.snapshot(); // after the last tick: the figures and the recording agree
            long ticks = s == null ? 0 : s.ticks();
            out.printf(Locale.ROOT, "ran %d servo ticks in %.2f s: %.1f Hz achieved", ticks, wall, ticks / wall);
            if (stats != null) {
                out.printf(Locale.ROOT, " (servo loop: %d missed ticks, period jitter p50 %.1f us, p99 %.1f us, max %.1f us)",
                        stats.missedTicks(), stats.p50JitterNanos() / 1e3, stats.p99JitterNanos() / 1e3, stats.maxJitterNanos() / 1e3);
            }
            out.println();
            if (s != null) {
                out.printf(Locale.ROOT, "force: max %.3f N, mean %.3f N while in contact, in contact %.1f %% of %d ready ticks;"
                                + " collider faults %d%n",
                        s.peakForce(), s.meanContactForce(), 100 * s.contactFraction(), s.readyTicks(),
                        session.collider().faultCount());
            }
            if (recording != null) {
                recording.writeCsv(record);
                out.printf(Locale.ROOT, "recorded %d ticks (t,x,y,z,fx,fy,fz) to %s%s%n", recording.size(), record,
                        recording.dropped() > 0 ? " (" + recording.dropped() + " more did not fit)" : "");
            }
            return OK;
        }
    }
}
