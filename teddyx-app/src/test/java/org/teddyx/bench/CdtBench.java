package org.teddyx.bench;

import java.io.IOException;
import java.io.InputStream;
import java.lang.management.ManagementFactory;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.Distribution;

/**
 * {@code ./teddyx bench cdt [--runs N] [--warm-ups N] [--sizes N,N,...] [--jts-max N]}: the exact
 * CDT ({@code Triangulator.triangulateValid(polygon, EXACT)}, the stroke validated beforehand) on
 * generated noisy blobs and near-circles (radius noise 1e-7 of the radius, so almost every four
 * points are cocircular), beside JTS's ConstrainedDelaunayTriangulator in the same JVM (on the
 * sizes up to {@code --jts-max}: it is quadratic) and beside Shewchuk's Triangle ({@code p}) through
 * the Python {@code triangle} package when it is installed, run back to back on the same polygon.
 * One line per family and size: median and p90 of each, the bytes one run allocates on the
 * calling thread (ours and JTS's: deterministic, unlike the times, and what decides how often the
 * collector runs; 1 MB = 10^6 bytes), and the ratio of ours to each peer's median (below 1: ours
 * is faster). Lives in the test scope, beside JTS.
 */
public final class CdtBench {
    /** Triangulations of 10,000 points before any timing. */
    private static final int JIT_ROUNDS = 60;
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    private CdtBench() {}

    public static void main(String[] args) throws Exception {
        run(args, System.out);
    }

    /** The bench, its lines to {@code out}. */
    static void run(String[] args, java.io.PrintStream out) throws Exception {
        int runs = 7, warmUps = 3, jtsMax = 100_000, jitRounds = JIT_ROUNDS;
        int[] sizes = {1_000, 10_000, 100_000, 1_000_000};
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--runs" -> runs = positive(args, ++i);
                case "--warm-ups" -> warmUps = Integer.parseInt(value(args, ++i));
                case "--jts-max" -> jtsMax = Integer.parseInt(value(args, ++i));
                case "--jit-rounds" -> jitRounds = Integer.parseInt(value(args, ++i));
                case "--sizes" -> sizes = Arrays.stream(value(args, ++i).split(",")).mapToInt(Integer::parseInt).toArray();
                default -> {
                    System.err.println("teddyx bench cdt: unknown option '" + args[i] + "' (--runs N, --warm-ups N, --sizes N,N, --jts-max N, --jit-rounds N)");
                    System.exit(2);
                }
            }
        }
        Path script = peerScript();
        boolean triangle = true;
        // The JIT first: both algorithms on both families until the compiled code settles, so the
        // first, smallest size is not timed in the interpreter.
        for (String family : new String[] {"blob", "near-circle"}) {
            double[][] xy = polygon(family, 10_000, new Random(1));
            Stroke s = StrokeValidator.validate(Stroke.of(xy[0], xy[1], null));
            Polygon p = jts(xy);
            for (int i = 0; i < jitRounds; i++) {
                Triangulator.triangulateValid(s, TriangulationMethod.EXACT);
                if (i % 10 == 0) {
                    ConstrainedDelaunayTriangulator.triangulate(p);
                }
            }
        }
        out.printf(Locale.ROOT, "%d runs after %d warm-ups (and %d rounds of 10,000 points for the JIT); ratio = ours / peer (median)%n",
                runs, warmUps, jitRounds);
        for (String family : new String[] {"blob", "near-circle"}) {
            for (int n : sizes) {
                double[][] xy = polygon(family, n, new Random(2024 + n));
                Stroke validated = StrokeValidator.validate(Stroke.of(xy[0], xy[1], null));
                double[] ours = new double[runs];
                long[] oursBytes = new long[runs];
                int triangles = 0;
                // The peers' garbage from the size before is collected now, not during our runs
                // (a concurrent collector would take the other core from them).
                System.gc();
                for (int r = -warmUps; r < runs; r++) {
                    long b0 = allocatedBytes(), t0 = System.nanoTime();
                    Triangulation t = Triangulator.triangulateValid(validated, TriangulationMethod.EXACT);
                    long t1 = System.nanoTime(), b1 = allocatedBytes();
                    triangles = t.triangles().size();
                    if (r >= 0) {
                        ours[r] = (t1 - t0) / 1e6;
                        oursBytes[r] = b1 - b0;
                    }
                }
                StringBuilder line = new StringBuilder(String.format(Locale.ROOT, "%s %,d points (%,d triangles): teddyx %s, %s",
                        family, n, triangles, figures(ours), allocation(oursBytes)));
                if (n <= jtsMax) {
                    System.gc();
                    Polygon p = jts(xy);
                    double[] peer = new double[runs];
                    long[] peerBytes = new long[runs];
                    for (int r = -warmUps; r < runs; r++) {
                        long b0 = allocatedBytes(), t0 = System.nanoTime();
                        ConstrainedDelaunayTriangulator.triangulate(p);
                        long t1 = System.nanoTime(), b1 = allocatedBytes();
                        if (r >= 0) {
                            peer[r] = (t1 - t0) / 1e6;
                            peerBytes[r] = b1 - b0;
                        }
                    }
                    line.append(String.format(Locale.ROOT, " | JTS %s, %s, ratio %.2f", figures(peer), allocation(peerBytes),
                            median(ours) / median(peer)));
                } else {
                    line.append(" | JTS skipped above --jts-max ").append(jtsMax);
                }
                double[] peer = triangle ? triangle(script, xy, warmUps, runs) : null;
                if (peer == null) {
                    triangle = false;
                    line.append(" | Triangle skipped: the Python packages numpy and triangle are not installed (pip install triangle)");
                } else {
                    line.append(String.format(Locale.ROOT, " | Triangle %s, ratio %.2f", figures(peer), median(ours) / median(peer)));
                }
                out.println(line);
            }
        }
    }

    /** The two families: a smooth blob with two lobes and pen jitter, and a circle with radius noise 1e-7. */
    static double[][] polygon(String family, int n, Random rnd) {
        double[] x = new double[n], y = new double[n];
        double p1 = rnd.nextDouble() * 6, p2 = rnd.nextDouble() * 6, spacing = 2 * Math.PI / n;
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            double r = family.equals("blob")
                    ? 1 + 0.25 * Math.sin(3 * a + p1) + 0.1 * Math.cos(5 * a + p2) + 0.5 * spacing * (rnd.nextDouble() - 0.5)
                    : 1 + 1e-7 * (rnd.nextDouble() - 0.5);
            x[i] = 400 + 200 * r * Math.cos(a);
            y[i] = 300 + 200 * r * Math.sin(a);
        }
        return new double[][] {x, y};
    }

    private static double[] triangle(Path script, double[][] xy, int warmUps, int runs) throws IOException, InterruptedException {
        Path data = Files.createTempFile("teddyx-cdt", ".f64");
        try {
            ByteBuffer b = ByteBuffer.allocate(16 * xy[0].length).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < xy[0].length; i++) {
                b.putDouble(xy[0][i]).putDouble(xy[1][i]);
            }
            Files.write(data, b.array());
            Process p = new ProcessBuilder("python3", script.toString(), data.toString(), Integer.toString(warmUps), Integer.toString(runs))
                    .redirectError(ProcessBuilder.Redirect.DISCARD).start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
            if (!p.waitFor(30, TimeUnit.MINUTES) || p.exitValue() != 0 || out.isEmpty()) {
                return null;
            }
            String[] parts = out.split("#")[0].trim().split(" ");
            return Arrays.stream(parts).mapToDouble(Double::parseDouble).toArray();
        } catch (IOException e) {
            return null;  // no python3
        } finally {
            Files.deleteIfExists(data);
        }
    }

    private static Path peerScript() throws IOException {
        Path script = Files.createTempFile("teddyx-triangle-peer", ".py");
        script.toFile().deleteOnExit();
        try (InputStream in = CdtBench.class.getResourceAsStream("triangle_peer.py")) {
            Files.write(script, in.readAllBytes());
        }
        return script;
    }

    private static Polygon jts(double[][] xy) {
        Coordinate[] ring = new Coordinate[xy[0].length + 1];
        for (int i = 0; i < xy[0].length; i++) {
            ring[i] = new Coordinate(xy[0][i], xy[1][i]);
        }
        ring[ring.length - 1] = ring[0].copy();
        return new GeometryFactory().createPolygon(ring);
    }

    private static String figures(double[] ms) {
        double[] s = ms.clone();
        Arrays.sort(s);
        return String.format(Locale.ROOT, "median %.2f ms, p90 %.2f ms", Distribution.rank(s, 0.5), Distribution.rank(s, 0.9));
    }

    /** Bytes allocated so far by the calling thread (HotSpot counts every TLAB's used part). */
    private static long allocatedBytes() {
        return THREADS.getCurrentThreadAllocatedBytes();
    }

    /** The median bytes one run allocated. */
    private static String allocation(long[] bytes) {
        long[] s = bytes.clone();
        Arrays.sort(s);
        return String.format(Locale.ROOT, "%.2f MB allocated per run", s[s.length / 2] / 1e6);
    }

    private static double median(double[] ms) {
        double[] s = ms.clone();
        Arrays.sort(s);
        return Distribution.rank(s, 0.5);
    }

    private static String value(String[] args, int i) {
        if (i >= args.length) {
            System.err.println("teddyx bench cdt: " + args[i - 1] + " needs a value");
            System.exit(2);
        }
        return args[i];
    }

    private static int positive(String[] args, int i) {
        int v = Integer.parseInt(value(args, i));
        if (v < 1) {
            System.err.println("teddyx bench cdt: " + args[i - 1] + " must be at least 1");
            System.exit(2);
        }
        return v;
    }
}
