package org.teddyx.testing;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.mesh.SelfIntersections;
import org.teddyx.mesh.TriangleMesh;

/**
 * An independent check that a triangle mesh bounds a solid the way a figure must: closed and
 * edge-manifold (every edge in exactly two faces), consistently oriented (the two faces on an
 * edge run along it in opposite directions), manifold at every vertex (its faces form one fan),
 * connected, of Euler characteristic 2 (genus 0), with no degenerate face, no two faces that
 * meet anywhere but at their shared vertices and edges (an exact triangle-triangle test over a
 * uniform grid), and outward-facing (positive enclosed volume, which for a closed, consistently
 * oriented surface that does not cross itself means its normals point out).
 */
public final class MeshChecker {
    /** Below this, twice a face's area over its longest edge squared is a degenerate (collinear) face. */
    static final double DEGENERATE_RATIO = 1e-12;

    private final TriangleMesh mesh;
    private final double[] p;
    private final int[] f;
    private final List<String> problems = new ArrayList<>();

    private MeshChecker(TriangleMesh mesh) {
        this.mesh = mesh;
        this.p = mesh.positions();
        this.f = mesh.triangles();
    }

    /** Every way in which {@code mesh} is not a well-formed closed genus-0 outward surface (empty when it is). */
    public static List<String> problems(TriangleMesh mesh) {
        MeshChecker c = new MeshChecker(mesh);
        c.run();
        return c.problems;
    }

    /** Fails with the first few problems when {@code mesh} is not well formed. */
    public static void assertWellFormed(TriangleMesh mesh, String what) {
        List<String> found = problems(mesh);
        if (!found.isEmpty()) {
            throw new AssertionError(what + " " + mesh + ": " + String.join("; ", found.subList(0, Math.min(5, found.size())))
                    + (found.size() > 5 ? "; and " + (found.size() - 5) + " more" : ""));
        }
    }

    private void problem(String s) {
        if (problems.size() < 50) {
            problems.add(s);
        }
    }

    private void run() {
        int faces = f.length / 3, vertices = p.length / 3;
        if (faces == 0) {
            problem("no faces");
            return;
        }
        for (int t = 0; t < faces; t++) {
            if (f[3 * t] == f[3 * t + 1] || f[3 * t + 1] == f[3 * t + 2] || f[3 * t + 2] == f[3 * t]) {
                problem("face " + t + " repeats a vertex");
            }
        }
        if (!problems.isEmpty()) {
            return;
        }
        DirectedEdges directed = new DirectedEdges(f.length);
        for (int t = 0; t < faces; t++) {
            for (int c = 0; c < 3; c++) {
                int a = f[3 * t + c], b = f[3 * t + (c + 1) % 3];
                int other = directed.put(key(a, b), t);
                if (other >= 0) {
                    problem("edge " + a + "->" + b + " runs the same way in faces " + other + " and " + t
                            + " (inconsistent orientation or non-manifold edge)");
                }
            }
        }
        int undirected = 0;
        for (int t = 0; t < faces; t++) {
            for (int c = 0; c < 3; c++) {
                int a = f[3 * t + c], b = f[3 * t + (c + 1) % 3];
                boolean twin = directed.get(key(b, a)) >= 0;
                if (!twin) {
                    problem("edge " + a + "-" + b + " has a face on one side only (a hole in the surface)");
                }
                if (a < b || !twin) {
                    undirected++;
                }
            }
        }
        if (!problems.isEmpty()) {
            return;
        }
        checkVertexFans(directed, vertices);
        checkConnected(vertices);
        int euler = vertices - undirected + faces;
        if (euler != 2) {
            problem("Euler characteristic V - E + F = " + vertices + " - " + undirected + " + " + faces + " = " + euler + ", not 2");
        }
        checkFaceShapes();
        checkVolume();
        if (problems.isEmpty()) {
            SelfIntersections.find(p, f, this::problem);
        }
    }

    /** Around each vertex, following face to face across edges must visit all its faces in one cycle. */
    private void checkVertexFans(DirectedEdges directed, int vertices) {
        int[] incident = new int[vertices];
        for (int v : f) {
            incident[v]++;
        }
        boolean[] seen = new boolean[vertices];
        for (int t = 0; t < f.length / 3; t++) {
            for (int c = 0; c < 3; c++) {
                int v = f[3 * t + c];
                if (seen[v]) {
                    continue;
                }
                seen[v] = true;
                // Face (v, a, b) has the directed edge b->v; the face across it has v->b, and is the
                // next face around v.
                int steps = 0, face = t, corner = c;
                do {
                    int b = f[3 * face + (corner + 2) % 3];
                    int next = directed.get(key(v, b));
                    if (next < 0) {
                        break;
                    }
                    face = next;
                    corner = cornerOf(face, v);
                    steps++;
                } while (face != t && steps <= incident[v]);
                if (steps != incident[v]) {
                    problem("vertex " + v + " " + at(v) + " has " + incident[v] + " faces but its fan has " + steps
                            + " (a pinched, non-manifold vertex)");
                }
            }
        }
        for (int v = 0; v < vertices; v++) {
            if (incident[v] == 0) {
                problem("vertex " + v + " " + at(v) + " is in no face");
            }
        }
    }

    private int cornerOf(int face, int v) {
        return f[3 * face] == v ? 0 : f[3 * face + 1] == v ? 1 : 2;
    }

    private void checkConnected(int vertices) {
        int[] parent = new int[vertices];
        for (int v = 0; v < vertices; v++) {
            parent[v] = v;
        }
        for (int t = 0; t < f.length / 3; t++) {
            union(parent, f[3 * t], f[3 * t + 1]);
            union(parent, f[3 * t], f[3 * t + 2]);
        }
        int components = 0;
        for (int v = 0; v < vertices; v++) {
            if (find(parent, v) == v) {
                components++;
            }
        }
        if (components != 1) {
            problem(components + " connected components, not 1");
        }
    }

    private static int find(int[] parent, int v) {
        while (parent[v] != v) {
            parent[v] = parent[parent[v]];
            v = parent[v];
        }
        return v;
    }

    private static void union(int[] parent, int a, int b) {
        parent[find(parent, a)] = find(parent, b);
    }

    private void checkFaceShapes() {
        for (int t = 0; t < f.length / 3; t++) {
            int a = f[3 * t], b = f[3 * t + 1], c = f[3 * t + 2];
            double cross = crossLength(a, b, c);
            double longest = Math.max(dist2(a, b), Math.max(dist2(b, c), dist2(c, a)));
            if (!(cross > DEGENERATE_RATIO * longest)) {
                problem("face " + t + " " + at(a) + " " + at(b) + " " + at(c) + " is degenerate (2 area / longest^2 = "
                        + cross / longest + ")");
            }
        }
    }

    private void checkVolume() {
        double volume = 0;
        for (int t = 0; t < f.length / 3; t++) {
            int a = 3 * f[3 * t], b = 3 * f[3 * t + 1], c = 3 * f[3 * t + 2];
            volume += p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1])
                    - p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c])
                    + p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
        }
        if (!(volume > 0)) {
            problem("enclosed volume " + volume / 6 + " is not positive: the faces point inward");
        }
    }

    private double crossLength(int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        return Math.sqrt(nx * nx + ny * ny + nz * nz);
    }

    private double dist2(int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return dx * dx + dy * dy + dz * dz;
    }

    private String at(int v) {
        return "(" + p[3 * v] + ", " + p[3 * v + 1] + ", " + p[3 * v + 2] + ")";
    }

    private static long key(int a, int b) {
        return ((long) a << 32) | (b & 0xffffffffL);
    }

    /** Directed edge to face, open addressing (a boxed map spends most of the check hashing). */
    private static final class DirectedEdges {
        private final long[] keys;
        private final int[] faces;
        private final int mask;

        DirectedEdges(int expected) {
            int capacity = Integer.highestOneBit(Math.max(8, expected) * 4);
            keys = new long[capacity];
            java.util.Arrays.fill(keys, -1);
            faces = new int[capacity];
            mask = capacity - 1;
        }

        /** Stores face for key; returns the face stored before, or -1. */
        int put(long key, int face) {
            int slot = slot(key);
            while (keys[slot] != -1 && keys[slot] != key) {
                slot = (slot + 1) & mask;
            }
            int before = keys[slot] == key ? faces[slot] : -1;
            keys[slot] = key;
            faces[slot] = face;
            return before;
        }

        int get(long key) {
            int slot = slot(key);
            while (keys[slot] != -1) {
                if (keys[slot] == key) {
                    return faces[slot];
                }
                slot = (slot + 1) & mask;
            }
            return -1;
        }

        private int slot(long key) {
            return (int) ((key * 0x9E3779B97F4A7C15L) >>> 40) & mask;
        }
    }
}
