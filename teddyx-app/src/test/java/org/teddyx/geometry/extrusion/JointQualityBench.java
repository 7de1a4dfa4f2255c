package org.teddyx.geometry.extrusion;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;
import org.teddyx.testing.EditedRegion;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

/**
 * Measures the random extrusions and cavities of ExtrusionTest and DiggingTest: per case the
 * whole figure's and the edited region's (the new part and the figure's vertices within eight
 * edge rings of it) largest and 99th-percentile dihedral angle and smallest-angle p5.
 * {@code java -cp ... org.teddyx.geometry.extrusion.JointQualityBench}.
 */
final class JointQualityBench {
    private JointQualityBench() {}

    public static void main(String[] args) {
        double[] worst = new double[6];
        int cases = 0, bad = 0;
        for (int kind = 0; kind < 3; kind++) {
            Random random = new Random(kind == 0 ? 5 : kind == 1 ? 17 : 11);
            double bold = kind == 1 ? 2.5 : 1;
            for (FigureStrokes.Named blob : FigureStrokes.blobs(kind == 0 ? 13 : kind == 1 ? 29 : 41, kind == 1 ? 6 : 10)) {
                TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
                for (int trial = 0; trial < (kind == 2 ? 4 : 1); trial++) {
                    boolean back = random.nextBoolean();
                    Drawn drawn = Drawn.random(random, figure, back, bold);
                    Extruded e;
                    try {
                        if (kind == 2) {
                            double thick = Drawn.height(figure, drawn.foot[0], drawn.foot[1], false)
                                    - Drawn.height(figure, drawn.foot[0], drawn.foot[1], true);
                            Drawn d = drawn.cavity((0.15 + 0.8 * random.nextDouble()) * thick, 0.5 * random.nextDouble());
                            e = Digging.dig(figure, d.baseX, d.baseY, d.silX, d.silY, back);
                        } else {
                            e = Extrusion.extrude(figure, drawn.baseX, drawn.baseY, drawn.silX, drawn.silY, back);
                        }
                    } catch (InvalidExtrusionException x) {
                        continue;
                    }
                    MeshQuality q = MeshQuality.of(e.mesh());
                    double[] region = region(e);
                    EditedRegion edited = EditedRegion.of(figure, e.mesh());
                    java.util.List<String> problems = MeshChecker.problems(e.mesh());
                    boolean formed = problems.isEmpty();
                    if (!formed) {
                        System.out.println("  " + problems.get(0));
                    }
                    System.out.printf(Locale.ROOT, "%s %-22s whole max %5.1f p99 %5.1f p5 %4.1f spread %.3f | region max %5.1f p99 %5.1f (ring %d) | edited max %5.1f p99 %5.1f p5 %4.1f foreign %d %s%n",
                            kind == 0 ? "extr" : kind == 1 ? "bold" : "dig ", blob.name(), q.dihedralMax(), q.dihedralP99(), q.minAngleP5(),
                            q.edgeSpread(), region[0], region[1], (int) region[2], edited.dihedralMax(), edited.dihedralP99(), edited.minAngleP5(),
                            edited.foreignKeptFaces(), formed ? "ok" : "BAD");
                    worst[4] = Math.max(worst[4], edited.dihedralP99());
                    worst[5] = Math.max(worst[5], q.edgeSpread());
                    bad += formed ? 0 : 1;
                    worst[0] = Math.max(worst[0], q.dihedralMax());
                    worst[1] = Math.max(worst[1], region[0]);
                    worst[2] = Math.max(worst[2], region[1]);
                    worst[3] = Math.max(worst[3], 180 - q.minAngleP5());
                    cases++;
                }
            }
        }
        System.out.printf(Locale.ROOT,
                "%d cases, %d not well formed: whole max %.1f; region max %.1f, region p99 %.1f, edited p99 %.1f; smallest-angle p5 at least %.1f; spread at most %.3f%n",
                cases, bad, worst[0], worst[1], worst[2], worst[4], 180 - worst[3], worst[5]);
    }

    /** The edited region's largest and 99th-percentile dihedral angle, and the ring (from the new part) of the largest. */
    static double[] region(Extruded e) {
        TriangleMesh m = e.mesh();
        int n = m.vertexCount(), first = n - e.newVertices();
        int[][] rings = VertexRings.of(m.triangles(), n);
        int[] ring = new int[n];
        Arrays.fill(ring, -1);
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        // Seeded at the rim: the figure's vertices with a neighbour on the new surface.
        for (int v = 0; v < first; v++) {
            for (int w : rings[v]) {
                if (w >= first && ring[v] < 0) {
                    ring[v] = 0;
                    queue.add(v);
                }
            }
        }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            for (int w : rings[v]) {
                if (ring[w] < 0) {
                    ring[w] = ring[v] + 1;
                    queue.add(w);
                }
            }
        }
        Map<Long, Integer> open = new HashMap<>();
        double[] angles = new double[3 * m.triangleCount()];
        int count = 0;
        double max = 0;
        int at = -1;
        for (int t = 0; t < m.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                int a = m.corner(t, k), b = m.corner(t, (k + 1) % 3);
                long key = Math.min(a, b) * (long) n + Math.max(a, b);
                Integer other = open.remove(key);
                if (other == null) {
                    open.put(key, t);
                    continue;
                }
                if (Math.max(ring[a], ring[b]) > 8) {
                    continue;
                }
                double angle = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, dot(normal(m, t), normal(m, other))))));
                angles[count++] = angle;
                if (angle > max) {
                    max = angle;
                    at = (a >= first && b >= first ? 100 : 0) + Math.min(ring[a], ring[b]);
                }
            }
        }
        double[] sorted = Arrays.copyOf(angles, count);
        Arrays.sort(sorted);
        return new double[] {max, sorted[(int) Math.min(count - 1, Math.round(0.99 * (count - 1)))], at};
    }

    private static double[] normal(TriangleMesh m, int t) {
        int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
        double ux = m.x(b) - m.x(a), uy = m.y(b) - m.y(a), uz = m.z(b) - m.z(a);
        double wx = m.x(c) - m.x(a), wy = m.y(c) - m.y(a), wz = m.z(c) - m.z(a);
        double[] nn = {uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx};
        double len = Math.sqrt(dot(nn, nn));
        return new double[] {nn[0] / len, nn[1] / len, nn[2] / len};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }
}
