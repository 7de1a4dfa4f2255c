package org.teddyx.mesh;

import java.util.HashMap;
import java.util.Map;

/** A unit-radius geodesic sphere: an icosahedron whose faces are split in four {@code levels} times. */
public final class Icosphere {
    private Icosphere() {}

    public static TriangleMesh create(int levels, double radius) {
        if (levels < 0 || levels > 8) {
            throw new IllegalArgumentException("levels must be 0..8, got " + levels);
        }
        double t = (1 + Math.sqrt(5)) / 2;
        double[][] v0 = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
        int[] f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
            3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        int vertices = 10 * (1 << (2 * levels)) + 2;
        double[] p = new double[3 * vertices];
        int n = 0;
        for (double[] v : v0) {
            double len = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            p[3 * n] = v[0] / len;
            p[3 * n + 1] = v[1] / len;
            p[3 * n + 2] = v[2] / len;
            n++;
        }
        for (int level = 0; level < levels; level++) {
            Map<Long, Integer> midpoints = new HashMap<>();
            int[] next = new int[f.length * 4];
            int k = 0;
            for (int i = 0; i < f.length; i += 3) {
                int a = f[i], b = f[i + 1], c = f[i + 2];
                int ab = midpoint(a, b, p, midpoints, n);
                if (ab == n) n++;
                int bc = midpoint(b, c, p, midpoints, n);
                if (bc == n) n++;
                int ca = midpoint(c, a, p, midpoints, n);
                if (ca == n) n++;
                int[] quad = {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca};
                System.arraycopy(quad, 0, next, k, 12);
                k += 12;
            }
            f = next;
        }
        for (int i = 0; i < p.length; i++) {
            p[i] *= radius;
        }
        return new TriangleMesh(p, f);
    }

    private static int midpoint(int a, int b, double[] p, Map<Long, Integer> cache, int free) {
        long key = a < b ? ((long) a << 32) | b : ((long) b << 32) | a;
        Integer known = cache.get(key);
        if (known != null) {
            return known;
        }
        double x = p[3 * a] + p[3 * b], y = p[3 * a + 1] + p[3 * b + 1], z = p[3 * a + 2] + p[3 * b + 2];
        double len = Math.sqrt(x * x + y * y + z * z);
        p[3 * free] = x / len;
        p[3 * free + 1] = y / len;
        p[3 * free + 2] = z / len;
        cache.put(key, free);
        return free;
    }
}
