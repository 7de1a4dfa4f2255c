package org.teddyx.mesh;

import java.util.Arrays;
import java.util.Locale;

/**
 * The shape of a triangle mesh, as the figure-quality bounds are stated: whether it is a closed
 * manifold and of which genus, its degenerate and turned-over faces, the distribution of the
 * smallest triangle angles and of the dihedral angles (the angle between the normals of the two
 * faces on an edge: 0 where the surface is flat, so it measures creases and ribs), how evenly long
 * its edges are, and its volume. Percentiles are {@link Distribution}'s nearest-rank ones.
 *
 * @param triangles the number of triangles
 * @param closed every edge has a face on each side
 * @param manifold every edge is in exactly two consistently oriented faces and the faces around
 *        every vertex form one fan
 * @param eulerCharacteristic V - E + F
 * @param genus handles of a closed manifold ((2 * components - V + E - F) / 2), -1 when not a closed manifold
 * @param zeroAreaFaces faces whose twice-area over their longest edge squared is below {@link #DEGENERATE_RATIO}
 * @param invertedFaces faces whose normal points against the surface around them (see {@link #of})
 * @param minAngle the smallest triangle angle, degrees
 * @param minAngleP5 the 5th percentile of each triangle's smallest angle, degrees
 * @param dihedralP95 the 95th percentile of the dihedral angle, degrees
 * @param dihedralP99 the 99th percentile of the dihedral angle, degrees
 * @param dihedralMax the largest dihedral angle, degrees
 * @param edgeSpread the standard deviation of the edge lengths over their mean
 * @param volume the signed enclosed volume (positive for an outward closed surface)
 */
public record MeshQuality(int triangles, boolean closed, boolean manifold, int eulerCharacteristic, int genus,
        int zeroAreaFaces, int invertedFaces, double minAngle, double minAngleP5, double dihedralP95,
        double dihedralP99, double dihedralMax, double edgeSpread, double volume) {
    /** Below this, twice a face's area over its longest edge squared is a zero-area (collinear) face. */
    public static final double DEGENERATE_RATIO = 1e-12;

    /**
     * Measures {@code mesh}. A face is inverted when its unit normal has a negative dot product
     * with the area-weighted normal of the other faces around its three corners: a fold-over
     * faces against the surface it lies in, while a crease or a dimple does not.
     */
    public static MeshQuality of(TriangleMesh mesh) {
        return new Measure(mesh).run();
    }

    /**
     * Which faces of {@code mesh} are inverted, by {@link #of}'s definition: a face whose normal
     * points against the area-weighted normal of the other faces at its corners.
     */
    public static boolean[] invertedFaces(TriangleMesh mesh) {
        Measure m = new Measure(mesh, false);
        m.normalsAndAreas();
        return m.invertedFlags(mesh.vertexCount());
    }

    /** The header of {@link #row}'s table. */
    public static String header() {
        return String.format(Locale.ROOT, "%9s %6s %5s %6s %6s %8s %8s %8s %8s %7s %6s %6s",
                "triangles", "closed", "genus", "zero", "invert", "minAngle", "angleP5", "dihP95", "dihP99", "dihMax",
                "spread", "vol");
    }

    /** One line of figures, under {@link #header}; the volume relative to {@code referenceVolume}. */
    public String row(double referenceVolume) {
        return String.format(Locale.ROOT, "%9d %6s %5d %6d %6d %8.2f %8.2f %8.2f %8.2f %7.2f %6.3f %6.3f",
                triangles, closed && manifold ? "yes" : "NO", genus, zeroAreaFaces, invertedFaces, minAngle, minAngleP5,
                dihedralP95, dihedralP99, dihedralMax, edgeSpread, volume / referenceVolume);
    }

    /** One line naming each figure, as {@code --report} prints it. */
    /** The figures a status bar has room for: smallest angle p5, dihedral p95 / p99 / max, edge-length spread. */
    public String brief() {
        return String.format(Locale.ROOT, "smallest angle p5 %.0f deg, dihedral p95 %.0f / p99 %.0f / max %.0f deg, edge spread %.2f",
                minAngleP5, dihedralP95, dihedralP99, dihedralMax, edgeSpread);
    }

    public String describe() {
        return String.format(Locale.ROOT,
                "triangles %d, %s, genus %d, zero-area faces %d, inverted faces %d, smallest angle min %.2f p5 %.2f deg, "
                        + "dihedral p95 %.2f p99 %.2f max %.2f deg, edge-length spread %.3f, volume %.6g",
                triangles, closed && manifold ? "closed manifold" : "NOT a closed manifold", genus, zeroAreaFaces,
                invertedFaces, minAngle, minAngleP5, dihedralP95, dihedralP99, dihedralMax, edgeSpread, volume);
    }

    /** The smallest angle of each triangle, in degrees (60 for an equilateral one, 0 for a degenerate one). */
    public static double[] minimumAngles(TriangleMesh mesh) {
        double[] out = new double[mesh.triangleCount()];
        double[] len = new double[3];
        for (int t = 0; t < out.length; t++) {
            sides(mesh, t, len);
            double a = len[0], b = len[1], c = len[2];
            // The smallest angle faces the shortest side; the law of cosines, clamped against rounding.
            double min = Math.min(a, Math.min(b, c));
            double p, q;
            if (min == a) {
                p = b;
                q = c;
            } else if (min == b) {
                p = a;
                q = c;
            } else {
                p = a;
                q = b;
            }
            double cos = p == 0 || q == 0 ? 1 : (p * p + q * q - min * min) / (2 * p * q);
            out[t] = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
        }
        return out;
    }

    /**
     * The aspect ratio of each triangle: circumradius over twice the inradius, 1 for an
     * equilateral triangle and growing without bound as it degenerates (infinite when flat).
     */
    public static double[] aspectRatios(TriangleMesh mesh) {
        double[] out = new double[mesh.triangleCount()];
        double[] len = new double[3];
        for (int t = 0; t < out.length; t++) {
            sides(mesh, t, len);
            double a = len[0], b = len[1], c = len[2];
            // R / 2r = abc / (8 (s - a)(s - b)(s - c)), with s the half perimeter.
            double s = 0.5 * (a + b + c);
            double d = 8 * (s - a) * (s - b) * (s - c);
            out[t] = d > 0 ? a * b * c / d : Double.POSITIVE_INFINITY;
        }
        return out;
    }

    /** How far from the origin, in sizes of the figure, {@link #volume} sums about the figure instead. */
    static final double FAR = 100;

    /**
     * The signed volume enclosed by a closed, outward-oriented mesh (divergence theorem). Summed
     * about the origin, a figure far from it loses the digits its volume is made of (a unit cube
     * 1e7 away measured 1e5 off, a figure 0.01 across a million away a negative volume): the
     * error grows as the cube of the distance over the size. So a figure whose box's middle lies
     * more than {@link #FAR} times its size from the origin is summed about that middle (a
     * billionth of the volume lost at most below that); one nearer, as every figure the pipeline
     * makes, about the origin as before (the remesher's fairing keeps that volume, to the last digit).
     */
    public static double volume(TriangleMesh mesh) {
        if (mesh.vertexCount() == 0) {
            return 0;
        }
        double[] box = mesh.bounds();
        double ox = (box[0] + box[3]) / 2, oy = (box[1] + box[4]) / 2, oz = (box[2] + box[5]) / 2;
        double across = Math.max(box[3] - box[0], Math.max(box[4] - box[1], box[5] - box[2]));
        if (Math.max(Math.abs(ox), Math.max(Math.abs(oy), Math.abs(oz))) <= FAR * across) {
            ox = oy = oz = 0;
        }
        double sum = 0;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
            double ax = mesh.x(a) - ox, ay = mesh.y(a) - oy, az = mesh.z(a) - oz;
            double bx = mesh.x(b) - ox, by = mesh.y(b) - oy, bz = mesh.z(b) - oz;
            double cx = mesh.x(c) - ox, cy = mesh.y(c) - oy, cz = mesh.z(c) - oz;
            sum += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
        }
        return sum / 6;
    }

    private static void sides(TriangleMesh mesh, int t, double[] out) {
        for (int k = 0; k < 3; k++) {
            int u = mesh.corner(t, (k + 1) % 3), w = mesh.corner(t, (k + 2) % 3);
            double dx = mesh.x(u) - mesh.x(w), dy = mesh.y(u) - mesh.y(w), dz = mesh.z(u) - mesh.z(w);
            out[k] = Vec3.length(dx, dy, dz);
        }
    }

    /** The measuring pass: a directed-edge table, then one loop per figure. */
    private static final class Measure {
        private final TriangleMesh mesh;
        private final int faces;
        private final long[] keys;
        private final int[] slotFace;
        private final double[] normal;
        private final double[] area;

        Measure(TriangleMesh mesh) {
            this(mesh, true);
        }

        /** {@code edges}: with the edge table the full measure needs (not for the inverted faces alone). */
        Measure(TriangleMesh mesh, boolean edges) {
            this.mesh = mesh;
            this.faces = mesh.triangleCount();
            int cap = edges ? Integer.highestOneBit(Math.max(4, 6 * faces)) * 2 : 0;
            this.keys = new long[cap];
            this.slotFace = new int[cap];
            Arrays.fill(keys, -1);
            this.normal = new double[3 * faces];
            this.area = new double[faces];
        }

        void normalsAndAreas() {
            double[] n = new double[3];
            for (int t = 0; t < faces; t++) {
                mesh.faceNormal(t, n);
                System.arraycopy(n, 0, normal, 3 * t, 3);
                area[t] = area(t);
            }
        }

        MeshQuality run() {
            boolean manifold = true, closed = true;
            normalsAndAreas();
            for (int t = 0; t < faces; t++) {
                for (int c = 0; c < 3; c++) {
                    int a = mesh.corner(t, c), b = mesh.corner(t, (c + 1) % 3);
                    if (a == b || !put(key(a, b), t)) {
                        manifold = false; // a repeated corner, or the edge runs the same way in two faces
                    }
                }
            }
            int edges = 0, zero = 0;
            double lengthSum = 0, lengthSquares = 0;
            double[] dihedral = new double[3 * faces];
            int dihedrals = 0;
            for (int t = 0; t < faces; t++) {
                if (2 * area[t] < DEGENERATE_RATIO * longestSquared(t)) {
                    zero++;
                }
                for (int c = 0; c < 3; c++) {
                    int a = mesh.corner(t, c), b = mesh.corner(t, (c + 1) % 3);
                    int other = get(key(b, a));
                    if (other < 0) {
                        closed = false;
                    }
                    if (a < b || other < 0) {
                        edges++;
                        double len = distance(a, b);
                        lengthSum += len;
                        lengthSquares += len * len;
                        if (other >= 0 && area[t] > 0 && area[other] > 0) {
                            dihedral[dihedrals++] = angle(t, other);
                        }
                    }
                }
            }
            int vertices = mesh.vertexCount();
            if (closed && manifold) {
                manifold = vertexFansAreSingle(vertices);
            }
            int euler = vertices - edges + faces;
            int genus = closed && manifold ? (2 * components(vertices) - euler) / 2 : -1;
            double[] angles = MeshQuality.minimumAngles(mesh);
            Arrays.sort(angles);
            double[] d = Arrays.copyOf(dihedral, dihedrals);
            Arrays.sort(d);
            double mean = edges == 0 ? 0 : lengthSum / edges;
            double variance = edges == 0 ? 0 : Math.max(0, lengthSquares / edges - mean * mean);
            return new MeshQuality(faces, closed, manifold, euler, genus, zero, inverted(vertices),
                    faces == 0 ? Double.NaN : angles[0], faces == 0 ? Double.NaN : Distribution.rank(angles, 0.05),
                    d.length == 0 ? 0 : Distribution.rank(d, 0.95), d.length == 0 ? 0 : Distribution.rank(d, 0.99),
                    d.length == 0 ? 0 : d[d.length - 1], mean == 0 ? 0 : Math.sqrt(variance) / mean, MeshQuality.volume(mesh));
        }

        /** Faces whose normal points against the area-weighted normal of the other faces at its corners. */
        private int inverted(int vertices) {
            int count = 0;
            for (boolean b : invertedFlags(vertices)) {
                if (b) {
                    count++;
                }
            }
            return count;
        }

        boolean[] invertedFlags(int vertices) {
            // The sum of (area times unit normal) of every face at each vertex.
            double[] around = new double[3 * vertices];
            for (int t = 0; t < faces; t++) {
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(t, c);
                    for (int k = 0; k < 3; k++) {
                        around[3 * v + k] += area[t] * normal[3 * t + k];
                    }
                }
            }
            boolean[] flags = new boolean[faces];
            for (int t = 0; t < faces; t++) {
                if (area[t] == 0) {
                    continue;
                }
                double dot = 0;
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(t, c);
                    for (int k = 0; k < 3; k++) {
                        // Leave the face itself out: three times, once per corner.
                        dot += normal[3 * t + k] * (around[3 * v + k] - area[t] * normal[3 * t + k]);
                    }
                }
                flags[t] = dot < 0;
            }
            return flags;
        }

        /** On a closed edge-manifold mesh: walking across edges around each vertex visits all its faces. */
        private boolean vertexFansAreSingle(int vertices) {
            int[] incident = new int[vertices];
            int[] first = new int[vertices];
            Arrays.fill(first, -1);
            for (int t = 0; t < faces; t++) {
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(t, c);
                    incident[v]++;
                    first[v] = t;
                }
            }
            for (int v = 0; v < vertices; v++) {
                if (first[v] < 0) {
                    continue;
                }
                int t = first[v], steps = 0;
                do {
                    // In face t the corner after v is w; the face on the other side of v -> w, reached
                    // through its twin w -> v, is the next face around v.
                    int c = cornerOf(t, v);
                    int w = mesh.corner(t, (c + 2) % 3);
                    t = get(key(v, w));
                    steps++;
                } while (t != first[v] && steps <= incident[v]);
                if (steps != incident[v]) {
                    return false;
                }
            }
            return true;
        }

        private int components(int vertices) {
            int[] parent = new int[vertices];
            for (int v = 0; v < vertices; v++) {
                parent[v] = v;
            }
            for (int t = 0; t < faces; t++) {
                union(parent, mesh.corner(t, 0), mesh.corner(t, 1));
                union(parent, mesh.corner(t, 1), mesh.corner(t, 2));
            }
            boolean[] used = new boolean[vertices];
            for (int t = 0; t < faces; t++) {
                for (int c = 0; c < 3; c++) {
                    used[mesh.corner(t, c)] = true;
                }
            }
            int count = 0;
            for (int v = 0; v < vertices; v++) {
                if (used[v] && find(parent, v) == v) {
                    count++;
                }
            }
            // A vertex in no face is no part of the surface.
            return count;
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

        private int cornerOf(int t, int v) {
            return mesh.corner(t, 0) == v ? 0 : mesh.corner(t, 1) == v ? 1 : 2;
        }

        private double angle(int s, int t) {
            double dot = Vec3.dot(normal, 3 * s, normal, 3 * t);
            return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, dot))));
        }

        private double area(int t) {
            int a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
            double ux = mesh.x(b) - mesh.x(a), uy = mesh.y(b) - mesh.y(a), uz = mesh.z(b) - mesh.z(a);
            double vx = mesh.x(c) - mesh.x(a), vy = mesh.y(c) - mesh.y(a), vz = mesh.z(c) - mesh.z(a);
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            return 0.5 * Vec3.length(nx, ny, nz);
        }

        private double longestSquared(int t) {
            double m = 0;
            for (int c = 0; c < 3; c++) {
                double d = distance(mesh.corner(t, c), mesh.corner(t, (c + 1) % 3));
                m = Math.max(m, d * d);
            }
            return m;
        }

        private double distance(int a, int b) {
            double dx = mesh.x(a) - mesh.x(b), dy = mesh.y(a) - mesh.y(b), dz = mesh.z(a) - mesh.z(b);
            return Vec3.length(dx, dy, dz);
        }

        private static long key(int a, int b) {
            return ((long) a << 32) | (b & 0xffffffffL);
        }

        /** Stores face t for directed edge key; false when the key was already there. */
        private boolean put(long key, int t) {
            int mask = keys.length - 1;
            int i = (int) (mix(key) & mask);
            while (keys[i] != -1) {
                if (keys[i] == key) {
                    return false;
                }
                i = (i + 1) & mask;
            }
            keys[i] = key;
            slotFace[i] = t;
            return true;
        }

        private int get(long key) {
            int mask = keys.length - 1;
            int i = (int) (mix(key) & mask);
            while (keys[i] != -1) {
                if (keys[i] == key) {
                    return slotFace[i];
                }
                i = (i + 1) & mask;
            }
            return -1;
        }

        private static long mix(long k) {
            k ^= k >>> 33;
            k *= 0xff51afd7ed558ccdL;
            k ^= k >>> 33;
            return k;
        }
    }
}
