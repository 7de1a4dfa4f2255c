package org.teddyx.cli.bench;

import java.io.OutputStream;
import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.teddyx.cli.Command;
import org.teddyx.cli.OptionValues;
import org.teddyx.cli.UsageException;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.haptics.Collider;
import org.teddyx.haptics.ForceModel;
import org.teddyx.haptics.HapticSettings;
import org.teddyx.haptics.SlidePath;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.mesh.Distribution;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.ObjReader;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code ./teddyx bench haptics}: servo-tick time (collision and force) along a sliding lap over
 * meshes of about 1k, 20k, 80k, 100k and 1.3M triangles (and the OBJ files of {@code --corpus DIR}),
 * beside ode4j's raw {@code collide} on the same path in the same run: p50 / p99 / max per tick,
 * contacts and bytes allocated per tick, for the thesis's whole-mesh set-up and for the chunked one,
 * each chunked force model beside its peer that reads ode4j's every contact. {@code --rows TEXT}
 * keeps the rows whose measure contains TEXT (e.g. {@code proxy}).
 */
@CommandLine.Command(name = "haptics", description = "servo-tick time sliding over 1k..1M-triangle meshes, beside raw ode4j collide and the every-contact set-up")
final class HapticsBench implements Command {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    /** A lap at about 0.1 m/s around a figure filling the Falcon's workspace. */
    private static final int LAP_TICKS = 2500;
    private static final double DEPTH = 0.001;
    /** Ticks of every row on the smallest mesh before the first printed row, for the JIT. */
    private static final int JIT_WARM_UP_TICKS = 20_000;

    @Option(names = "--ticks", paramLabel = "N", converter = OptionValues.Positive.class, description = "ticks per row")
    private int ticks = 3000;

    @Option(names = "--max-triangles", paramLabel = "N", converter = OptionValues.Positive.class, description = "skip larger meshes")
    private int maxTriangles = 2_000_000;

    @Option(names = "--corpus", paramLabel = "DIR", description = "a folder of OBJ meshes to add")
    private Path corpus;

    @Option(names = "--rows", paramLabel = "TEXT", description = "keep the rows whose measure names TEXT")
    private String rows = "";

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        List<Object[]> meshes = new ArrayList<>();
        for (int level : new int[] {3, 5, 6}) {
            meshes.add(new Object[] {"icosphere L" + level, Shapes.icosphere(level, 1)});
        }
        // About 100k triangles, a size the icosphere's levels skip (82k, 328k).
        meshes.add(new Object[] {"icosphere L3 split 9", splitSphere(Shapes.icosphere(3, 1), 9)});
        meshes.add(new Object[] {"icosphere L8", Shapes.icosphere(8, 1)});
        if (corpus != null) {
            if (!Files.isDirectory(corpus)) {
                throw new UsageException("--corpus " + corpus + " is not a folder");
            }
            try (Stream<Path> files = Files.list(corpus)) {
                for (Path p : files.filter(f -> f.toString().endsWith(".obj")).sorted().toList()) {
                    meshes.add(new Object[] {p.getFileName().toString(), ObjReader.read(p).mesh()});
                }
            }
        }
        HapticSettings defaults = HapticSettings.defaults(ForceModel.THESIS);
        out.printf(Locale.ROOT, "haptics bench: %d ticks per row after a half-lap warm-up; cursor %.1f mm, %.1f mm deep, lap %d ticks;%n",
                ticks, 1000 * defaults.cursorRadius(), 1000 * DEPTH, LAP_TICKS);
        out.printf(Locale.ROOT, "every row run first for %d ticks on the smallest mesh, unprinted (the JIT's warm-up)%n", JIT_WARM_UP_TICKS);
        out.printf(Locale.ROOT, "figure fitted to the Falcon's workspace (radius %.0f mm); %s, %s%n",
                800 * DeviceCapabilities.NOVINT_FALCON.workspaceHalfWidth(), System.getProperty("java.vm.name"),
                System.getProperty("java.version"));
        // The JIT's warm-up: a half lap before each row is not enough for it to compile the ticks'
        // code, and the first rows (the smallest mesh's) measured code half interpreted, at up to
        // twice its time (proxy p50 16.6 us at 1,280 triangles, 7.5 once compiled). Every row
        // runs first, unprinted, on the smallest mesh.
        benchMesh("warm-up", (TriangleMesh) meshes.get(0)[1], JIT_WARM_UP_TICKS, rows, new PrintStream(OutputStream.nullOutputStream()));
        out.printf(Locale.ROOT, "%-26s %9s %-28s %9s %9s %9s %9s %10s%n", "mesh", "triangles", "measure", "p50 us", "p99 us", "max us",
                "contacts", "bytes/tick");
        for (Object[] m : meshes) {
            TriangleMesh mesh = (TriangleMesh) m[1];
            if (mesh.triangleCount() > maxTriangles) {
                continue;
            }
            benchMesh((String) m[0], mesh, ticks, rows, out);
        }
        return Command.OK;
    }

    /** Benches the rows whose measure contains {@code rows} (all for ""). */
    private static void benchMesh(String name, TriangleMesh mesh, int ticks, String rows, PrintStream out) {
        ViewTransform view = ViewTransform.fit(mesh.bounds(), DeviceCapabilities.NOVINT_FALCON, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
        long t0 = System.nanoTime();
        CollisionModel chunked = CollisionModel.prepare(mesh);
        long t1 = System.nanoTime();
        boolean wanted = wants(rows, "ode4j collide, whole mesh") || wants(rows, "tick thesis, whole (thesis)");
        CollisionModel whole = wanted ? CollisionModel.prepareWhole(mesh) : null; // seconds on the largest meshes
        long t2 = System.nanoTime();
        double radius = HapticSettings.DEFAULT_CURSOR_RADIUS;
        double[] path = SlidePath.lap(mesh, view, radius, DEPTH, LAP_TICKS);
        if (path.length == 0) {
            out.printf(Locale.ROOT, "%-26s %9d no surface found along the lap%n", name, mesh.triangleCount());
            return;
        }
        String label = String.format(Locale.ROOT, "%-26s %9d", name, mesh.triangleCount());
        out.printf(Locale.ROOT, "%s build: chunked %.0f ms (%d ode4j trimeshes), whole %.0f ms%n", label, (t1 - t0) / 1e6,
                chunked.geomCount(), (t2 - t1) / 1e6);
        // The thesis's single trimesh costs milliseconds per call on the largest meshes: fewer ticks there.
        int wholeTicks = mesh.triangleCount() > 300_000 ? Math.min(ticks, 300) : ticks;
        double rMesh = radius / view.scale();
        if (wants(rows, "ode4j collide, whole mesh")) {
            row(label, "ode4j collide, whole mesh", wholeTicks, path, (p, i) -> {
                double[] q = new double[3];
                view.toMesh(p[3 * i], p[3 * i + 1], p[3 * i + 2], q);
                return whole.odeCollideOnly(q[0], q[1], q[2], rMesh);
            }, out);
        }
        if (wants(rows, "ode4j collide, chunks")) {
            row(label, "ode4j collide, chunks", ticks, path, (p, i) -> {
                double[] q = new double[3];
                view.toMesh(p[3 * i], p[3 * i + 1], p[3 * i + 2], q);
                return chunked.odeCollideOnly(q[0], q[1], q[2], rMesh);
            }, out);
        }
        if (wants(rows, "tick thesis, whole (thesis)")) {
            tickRow(label, "tick thesis, whole (thesis)", Collider.everyContact(HapticSettings.defaults(ForceModel.THESIS)), whole, view,
                    wholeTicks, path, out);
        }
        for (ForceModel model : ForceModel.values()) {
            // The peer: ode4j's every contact (the thesis's filter over all of them; the proxy's planes from all of them).
            String peer = "tick " + model.word() + ", chunked, every";
            if (model != ForceModel.NAIVE && wants(rows, peer)) {
                tickRow(label, peer, Collider.everyContact(HapticSettings.defaults(model)), chunked, view, ticks, path, out);
            }
            String measure = "tick " + model.word() + ", chunked";
            if (wants(rows, measure)) {
                tickRow(label, measure, new Collider(HapticSettings.defaults(model)), chunked, view, ticks, path, out);
            }
        }
        if (wants(rows, "cpu tick proxy")) {
            cpuRows(label, chunked, view, ticks, path, out);
        }
    }

    /**
     * The thread's CPU time per tick of the app's proxy (its moves swept in closed form), the
     * proxy that samples and bisects its moves, and the app's thesis model, interleaved tick by
     * tick on the same lap (each tick the three in turn, the first of them changing from tick to
     * tick), so that a machine busy with other work costs the three alike and a preemption does
     * not count as the tick's time.
     */
    private static void cpuRows(String label, CollisionModel model, ViewTransform view, int ticks, double[] path, PrintStream out) {
        String[] names = {"cpu tick proxy, swept", "cpu tick proxy, sampled", "cpu tick thesis, chunked"};
        Collider[] colliders = {new Collider(HapticSettings.defaults(ForceModel.PROXY)),
            Collider.sampledProxy(HapticSettings.defaults(ForceModel.PROXY)), new Collider(HapticSettings.defaults(ForceModel.THESIS))};
        int n = colliders.length, samples = path.length / 3;
        double[] position = new double[3], force = new double[3];
        long[] clock = new long[n];
        for (int c = 0; c < n; c++) {
            approach(colliders[c], model, view, path, clock, c);
        }
        int warmup = Math.max(200, Math.min(ticks, samples / 2));
        long[][] cpu = new long[n][ticks];
        long[] bytes = new long[n], contacts = new long[n];
        long id = Thread.currentThread().getId();
        for (int i = -warmup; i < ticks; i++) {
            int k = (warmup + i) % samples;
            System.arraycopy(path, 3 * k, position, 0, 3);
            for (int j = 0; j < n; j++) {
                int c = (j + Math.floorMod(i, n)) % n;
                clock[c] += 1_000_000;
                long allocated = THREADS.getThreadAllocatedBytes(id);
                long a = THREADS.getCurrentThreadCpuTime();
                colliders[c].tick(position, clock[c], force);
                long b = THREADS.getCurrentThreadCpuTime();
                allocated = THREADS.getThreadAllocatedBytes(id) - allocated;
                if (i >= 0) {
                    cpu[c][i] = b - a;
                    bytes[c] += allocated;
                    contacts[c] += colliders[c].lastContactCount();
                }
            }
        }
        for (int c = 0; c < n; c++) {
            long[] times = cpu[c];
            Arrays.sort(times);
            out.printf(Locale.ROOT, "%s %-28s %9.1f %9.1f %9.1f %9.1f %10d%n", label, names[c], Distribution.rank(times, 0.5) / 1e3,
                    Distribution.rank(times, 0.99) / 1e3, times[ticks - 1] / 1e3, (double) contacts[c] / ticks, bytes[c] / ticks);
            if (colliders[c].faultCount() > 0) {
                out.println("  faults: " + colliders[c].faultCount() + ", last: " + colliders[c].lastFault());
            }
        }
    }

    /**
     * In from outside, as a hand comes: the proxy is placed only where the device is clear of the
     * figure, and the gate arms only on small forces; then the lap, 1 mm deep, can begin.
     */
    private static void approach(Collider collider, CollisionModel model, ViewTransform view, double[] path, long[] clock, int c) {
        collider.setModel(model);
        collider.setView(view);
        double[] position = new double[3], force = new double[3], centre = new double[3];
        double[] b = model.mesh().bounds();
        view.toDevice((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, centre);
        for (int k = 0; k <= 100; k++) {
            double t = 1.5 - 0.5 * Math.min(1, k / 80.0);
            for (int j = 0; j < 3; j++) {
                position[j] = centre[j] + t * (path[j] - centre[j]);
            }
            collider.tick(position, clock[c] += 1_000_000, force);
        }
    }

    private static boolean wants(String rows, String measure) {
        return measure.contains(rows);
    }

    /**
     * A unit sphere from {@code base}'s triangles each split into {@code n * n} on a grid of its
     * own, the new vertices pushed out onto the sphere; shared edges share their vertices.
     */
    static TriangleMesh splitSphere(TriangleMesh base, int n) {
        java.util.Map<String, Integer> index = new java.util.HashMap<>();
        List<double[]> points = new ArrayList<>();
        int[] triangles = new int[3 * base.triangleCount() * n * n];
        int k = 0;
        int[][] grid = new int[n + 1][n + 1];
        for (int t = 0; t < base.triangleCount(); t++) {
            int a = base.corner(t, 0), b = base.corner(t, 1), c = base.corner(t, 2);
            for (int i = 0; i <= n; i++) {
                for (int j = 0; i + j <= n; j++) {
                    double u = (double) i / n, v = (double) j / n, w = 1 - u - v;
                    double x = w * base.x(a) + u * base.x(b) + v * base.x(c);
                    double y = w * base.y(a) + u * base.y(b) + v * base.y(c);
                    double z = w * base.z(a) + u * base.z(b) + v * base.z(c);
                    double l = Math.sqrt(x * x + y * y + z * z);
                    double[] q = {x / l, y / l, z / l};
                    String key = Math.round(q[0] * 1e9) + "," + Math.round(q[1] * 1e9) + "," + Math.round(q[2] * 1e9);
                    grid[i][j] = index.computeIfAbsent(key, s -> {
                        points.add(q);
                        return points.size() - 1;
                    });
                }
            }
            for (int i = 0; i < n; i++) {
                for (int j = 0; i + j < n; j++) {
                    triangles[k++] = grid[i][j];
                    triangles[k++] = grid[i + 1][j];
                    triangles[k++] = grid[i][j + 1];
                    if (i + j + 1 < n) {
                        triangles[k++] = grid[i + 1][j];
                        triangles[k++] = grid[i + 1][j + 1];
                        triangles[k++] = grid[i][j + 1];
                    }
                }
            }
        }
        double[] positions = new double[3 * points.size()];
        for (int i = 0; i < points.size(); i++) {
            System.arraycopy(points.get(i), 0, positions, 3 * i, 3);
        }
        return new TriangleMesh(positions, triangles);
    }

    private interface Step {
        int run(double[] path, int i);
    }

    private static void tickRow(String label, String measure, Collider collider, CollisionModel model, ViewTransform view, int ticks,
            double[] path, PrintStream out) {
        double[] position = new double[3], force = new double[3], proxy = new double[3];
        long[] clock = {0};
        approach(collider, model, view, path, clock, 0);
        long[] placed = {0, 0};
        row(label, measure, ticks, path, (p, i) -> {
            System.arraycopy(p, 3 * i, position, 0, 3);
            clock[0] += 1_000_000;
            collider.tick(position, clock[0], force);
            placed[0] += collider.proxyPosition(proxy) ? 1 : 0;
            placed[1]++;
            return collider.lastContactCount();
        }, out);
        if (collider.settings().model() == ForceModel.PROXY) {
            out.printf(Locale.ROOT, "  proxy placed (held on the surface) in %d of %d ticks%n", placed[0], placed[1]);
        }
        if (collider.faultCount() > 0) {
            out.println("  faults: " + collider.faultCount() + ", last: " + collider.lastFault());
        }
    }

    private static void row(String label, String measure, int ticks, double[] path, Step step, PrintStream out) {
        int samples = path.length / 3;
        int warmup = Math.max(200, Math.min(ticks, samples / 2));
        for (int i = 0; i < warmup; i++) {
            step.run(path, i % samples);
        }
        long[] times = new long[ticks];
        long contacts = 0;
        long id = Thread.currentThread().getId();
        long allocated = THREADS.getThreadAllocatedBytes(id);
        for (int i = 0; i < ticks; i++) {
            int k = (warmup + i) % samples;
            long a = System.nanoTime();
            contacts += step.run(path, k);
            times[i] = System.nanoTime() - a;
        }
        allocated = THREADS.getThreadAllocatedBytes(id) - allocated;
        Arrays.sort(times);
        out.printf(Locale.ROOT, "%s %-28s %9.1f %9.1f %9.1f %9.1f %10d%n", label, measure, Distribution.rank(times, 0.5) / 1e3,
                Distribution.rank(times, 0.99) / 1e3, times[ticks - 1] / 1e3, (double) contacts / ticks, allocated / ticks);
    }
}
