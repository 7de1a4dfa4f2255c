package org.teddyx.geometry.cutting;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.remesh.SeamRemesher;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;

/**
 * Where the worst 1 % of the edited region's dihedral angles lie on CutQualityBench's random
 * rounded cuts: each such edge's distance from the sharp cut's rim in the figure's mean edge
 * lengths, whether its ends come from the cap, the figure or the rim, and how many of them are
 * held. {@code java -cp ... org.teddyx.geometry.cutting.SeamEdgeBench}.
 */
final class SeamEdgeBench {
    private SeamEdgeBench() {}

    public static void main(String[] args) {
        Random random = new Random(11);
        int[][] histogram = new int[12][6];
        for (FigureStrokes.Named blob : FigureStrokes.blobs(5, 8)) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            double[][] stroke = CuttingTest.randomStroke(random, figure.bounds());
            Cut sharp = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT, false);
            TriangleMesh s = sharp.mesh();
            int first = s.triangleCount() - sharp.faceTriangles();
            boolean[] onCap = new boolean[s.vertexCount()], onFigure = new boolean[s.vertexCount()];
            for (int t = 0; t < s.triangleCount(); t++) {
                for (int k = 0; k < 3; k++) {
                    (t >= first ? onCap : onFigure)[s.corner(t, k)] = true;
                }
            }
            boolean[] rim = new boolean[s.vertexCount()];
            int rims = 0;
            for (int v = 0; v < rim.length; v++) {
                rim[v] = onCap[v] && onFigure[v];
                rims += rim[v] ? 1 : 0;
            }
            double[] rimXyz = new double[3 * rims];
            for (int v = 0, k = 0; v < rim.length; v++) {
                if (rim[v]) {
                    rimXyz[k++] = s.x(v);
                    rimXyz[k++] = s.y(v);
                    rimXyz[k++] = s.z(v);
                }
            }
            double unit = meanEdge(figure);
            double[] crease = new double[s.vertexCount()];
            Map<Long, Integer> sharpOpen = new HashMap<>();
            for (int t = 0; t < s.triangleCount(); t++) {
                for (int k = 0; k < 3; k++) {
                    int a = s.corner(t, k), b = s.corner(t, (k + 1) % 3);
                    long key = Math.min(a, b) * (long) s.vertexCount() + Math.max(a, b);
                    Integer other = sharpOpen.remove(key);
                    if (other == null) {
                        sharpOpen.put(key, t);
                    } else if (rim[a] && rim[b]) {
                        double d = dihedral(s, t, other);
                        crease[a] = Math.max(crease[a], d);
                        crease[b] = Math.max(crease[b], d);
                    }
                }
            }
            int[] rimIndex = new int[rims];
            for (int v = 0, k = 0; v < rim.length; v++) {
                if (rim[v]) {
                    rimIndex[k++] = v;
                }
            }
            int over120 = 0;
            double creaseMax = 0;
            for (int v : rimIndex) {
                over120 += crease[v] > 120 ? 1 : 0;
                creaseMax = Math.max(creaseMax, crease[v]);
            }
            SeamRemesher.Remeshed r = SeamRemesher.remesh(s, rim, Cutting.RIM_RINGS);
            TriangleMesh m = r.mesh();
            int n = m.vertexCount();
            // every edge with a free end or a face with a free corner
            boolean[] freeFace = new boolean[m.triangleCount()];
            for (int t = 0; t < freeFace.length; t++) {
                freeFace[t] = !r.kept()[m.corner(t, 0)] || !r.kept()[m.corner(t, 1)] || !r.kept()[m.corner(t, 2)];
            }
            Map<Long, Integer> open = new HashMap<>();
            int count = 0;
            double[] angle = new double[3 * m.triangleCount()];
            int[] a0 = new int[angle.length], b0 = new int[angle.length];
            for (int t = 0; t < m.triangleCount(); t++) {
                for (int k = 0; k < 3; k++) {
                    int a = m.corner(t, k), b = m.corner(t, (k + 1) % 3);
                    long key = Math.min(a, b) * (long) n + Math.max(a, b);
                    Integer other = open.remove(key);
                    if (other == null) {
                        open.put(key, t);
                    } else if (freeFace[t] || freeFace[other]) {
                        angle[count] = dihedral(m, t, other);
                        a0[count] = a;
                        b0[count++] = b;
                    }
                }
            }
            Integer[] order = new Integer[count];
            for (int i = 0; i < count; i++) {
                order[i] = i;
            }
            Arrays.sort(order, (i, j) -> Double.compare(angle[j], angle[i]));
            int worst = Math.max(1, count / 100);
            StringBuilder line = new StringBuilder();
            for (int w = 0; w < worst; w++) {
                int e = order[w], a = a0[e], b = b0[e];
                double mx = (m.x(a) + m.x(b)) / 2, my = (m.y(a) + m.y(b)) / 2, mz = (m.z(a) + m.z(b)) / 2;
                double d = Double.POSITIVE_INFINITY;
                int near = -1;
                for (int i = 0; i < rimXyz.length; i += 3) {
                    double dd = Math.sqrt(sq(rimXyz[i] - mx) + sq(rimXyz[i + 1] - my) + sq(rimXyz[i + 2] - mz));
                    if (dd < d) {
                        d = dd;
                        near = rimIndex[i / 3];
                    }
                }
                int held = (r.kept()[a] ? 1 : 0) + (r.kept()[b] ? 1 : 0);
                int side = side(r.source()[a], onCap, rim) + side(r.source()[b], onCap, rim);
                int bin = (int) Math.min(11, d / unit);
                histogram[bin][held == 0 ? (side < 2 ? 0 : side > 2 ? 2 : 1) : held == 1 ? 3 : 4]++;
                if (w < 6) {
                    line.append(String.format(Locale.ROOT, " %.1f@%.1f%s(%.0f)", angle[e], d / unit, held > 0 ? "h" + held : side < 2 ? "f" : side > 2 ? "c" : "r", crease[near]));
                }
            }
            System.out.printf(Locale.ROOT, "%-22s %d region edges, rim %d (crease max %.0f, %d over 120), worst %d:%s%n", blob.name(), count, rims, creaseMax, over120, worst, line);
        }
        System.out.println("distance (mean edges) | free figure-side | free rim/mixed | free cap-side | one end held | both held");
        for (int i = 0; i < histogram.length; i++) {
            System.out.printf(Locale.ROOT, "%2d-%2d %5d %5d %5d %5d %5d%n", i, i + 1, histogram[i][0], histogram[i][1], histogram[i][2], histogram[i][3], histogram[i][4]);
        }
    }

    /** 0 for a figure vertex, 1 for a rim one, 2 for a cap one. */
    private static int side(int source, boolean[] onCap, boolean[] rim) {
        return rim[source] ? 1 : onCap[source] ? 2 : 0;
    }

    private static double meanEdge(TriangleMesh m) {
        double sum = 0;
        for (int t = 0; t < m.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                int a = m.corner(t, k), b = m.corner(t, (k + 1) % 3);
                sum += Math.sqrt(sq(m.x(a) - m.x(b)) + sq(m.y(a) - m.y(b)) + sq(m.z(a) - m.z(b)));
            }
        }
        return sum / (3 * m.triangleCount());
    }

    private static double dihedral(TriangleMesh m, int t, int u) {
        double[] p = normal(m, t), q = normal(m, u);
        double cx = p[1] * q[2] - p[2] * q[1], cy = p[2] * q[0] - p[0] * q[2], cz = p[0] * q[1] - p[1] * q[0];
        return Math.toDegrees(Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), p[0] * q[0] + p[1] * q[1] + p[2] * q[2]));
    }

    private static double[] normal(TriangleMesh m, int t) {
        int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
        double ux = m.x(b) - m.x(a), uy = m.y(b) - m.y(a), uz = m.z(b) - m.z(a);
        double wx = m.x(c) - m.x(a), wy = m.y(c) - m.y(a), wz = m.z(c) - m.z(a);
        return new double[] {uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx};
    }

    private static double sq(double v) {
        return v * v;
    }
}
