package org.teddyx.testing;

import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.CameraMatrices;

/**
 * The pixels a mesh covers, found in software from the same matrices OpenGL was given: an
 * oracle independent of the GL rasterizer. Rows are bottom first, as {@code glReadPixels} gives them.
 */
public final class Silhouettes {
    private Silhouettes() {}

    /** Pixel centres of a {@code w} x {@code h} view covered by some projected triangle of {@code m}. */
    public static boolean[] project(TriangleMesh m, CameraMatrices camera, int w, int h) {
        boolean[] cover = new boolean[w * h];
        double[] pa = new double[3], pb = new double[3], pc = new double[3];
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
            camera.project(m.x(a), m.y(a), m.z(a), w, h, pa);
            camera.project(m.x(b), m.y(b), m.z(b), w, h, pb);
            camera.project(m.x(c), m.y(c), m.z(c), w, h, pc);
            int x0 = (int) Math.max(0, Math.floor(Math.min(pa[0], Math.min(pb[0], pc[0]))));
            int x1 = (int) Math.min(w - 1, Math.ceil(Math.max(pa[0], Math.max(pb[0], pc[0]))));
            int y0 = (int) Math.max(0, Math.floor(Math.min(pa[1], Math.min(pb[1], pc[1]))));
            int y1 = (int) Math.min(h - 1, Math.ceil(Math.max(pa[1], Math.max(pb[1], pc[1]))));
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    double px = x + 0.5, py = y + 0.5;
                    double d1 = edge(pa, pb, px, py), d2 = edge(pb, pc, px, py), d3 = edge(pc, pa, px, py);
                    boolean neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
                    if (!(neg && pos)) {
                        cover[y * w + x] = true;
                    }
                }
            }
        }
        return cover;
    }

    /** Intersection over union of two masks. */
    public static double iou(boolean[] a, boolean[] b) {
        int both = 0, either = 0;
        for (int i = 0; i < a.length; i++) {
            if (a[i] && b[i]) both++;
            if (a[i] || b[i]) either++;
        }
        return either == 0 ? 1 : (double) both / either;
    }

    public static int count(boolean[] a) {
        int n = 0;
        for (boolean b : a) {
            if (b) n++;
        }
        return n;
    }

    private static double edge(double[] p, double[] q, double x, double y) {
        return (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
    }
}
