package org.teddyx.mesh;

import java.util.Optional;
import java.util.function.Consumer;

/**
 * Finds pairs of faces that meet where they should not: anywhere, for faces with no vertex in
 * common; anywhere but that vertex, for faces with one; beyond their edge (folded flat onto each
 * other), for faces with two. Touching counts as meeting. Candidate pairs come from a uniform
 * grid of face bounding boxes; each pair is decided with exact orientation signs.
 *
 * <p>Two triangles in different planes meet, if at all, along a segment whose ends lie on the
 * boundary of one or the other, so they meet exactly when an edge of one meets the other; in a
 * common plane the same edge tests, done in 2D, plus a corner inside the other, decide it.
 */
public final class SelfIntersections {
    private final double[] p;
    private final int[] f;

    private SelfIntersections(double[] p, int[] f) {
        this.p = p;
        this.f = f;
    }

    /** Reports each offending pair of faces of positions {@code p} and faces {@code f} to {@code report} (the first 20). */
    public static void find(double[] p, int[] f, Consumer<String> report) {
        new SelfIntersections(p, f).scan(report);
    }

    /** Whether any two faces of {@code mesh} meet where they should not. */
    public static boolean any(TriangleMesh mesh) {
        return !pairs(mesh, 1).isEmpty();
    }

    /**
     * The centroid of the first face numbered {@code first} or later found meeting another face
     * where it should not, or empty: for a surface grown by faces appended to one already known
     * sound, which need only be tested against each other and the rest.
     */
    public static Optional<double[]> meetingOfAdded(TriangleMesh mesh, int first) {
        SelfIntersections s = new SelfIntersections(mesh.positions(), mesh.triangles());
        double[][] found = {null};
        s.scan(first, (a, b) -> {
            if (found[0] == null) {
                found[0] = s.centroid(Math.max(a, b));
            }
        }, 1);
        return Optional.ofNullable(found[0]);
    }

    /** Up to {@code limit} pairs of faces of {@code mesh} that meet where they should not, each as {s, t}. */
    public static java.util.List<int[]> pairs(TriangleMesh mesh, int limit) {
        java.util.List<int[]> found = new java.util.ArrayList<>();
        new SelfIntersections(mesh.positions(), mesh.triangles()).scan(0, (a, b) -> found.add(new int[] {a, b}), limit);
        return found;
    }

    private double[] centroid(int t) {
        double[] c = new double[3];
        for (int k = 0; k < 3; k++) {
            c[k] = (p[3 * f[3 * t] + k] + p[3 * f[3 * t + 1] + k] + p[3 * f[3 * t + 2] + k]) / 3;
        }
        return c;
    }

    private void scan(Consumer<String> report) {
        scan(0, (s, t) -> report.accept("faces " + s + " and " + t + " intersect: " + describe(s) + " / " + describe(t)), 20);
    }

    /** Reports up to {@code limit} offending pairs of which at least one face is numbered {@code first} or later. */
    private void scan(int first, java.util.function.BiConsumer<Integer, Integer> report, int limit) {
        int faces = f.length / 3;
        double[] box = new double[6 * faces];
        double[] all = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        double extent = 0;
        for (int t = 0; t < faces; t++) {
            for (int k = 0; k < 3; k++) {
                double lo = Double.MAX_VALUE, hi = -Double.MAX_VALUE;
                for (int c = 0; c < 3; c++) {
                    double v = p[3 * f[3 * t + c] + k];
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
                box[6 * t + k] = lo;
                box[6 * t + 3 + k] = hi;
                all[k] = Math.min(all[k], lo);
                all[k + 3] = Math.max(all[k + 3], hi);
                extent += hi - lo;
            }
        }
        double cell = Math.max(extent / (3.0 * faces), 1e-300);
        int[] dims = new int[3];
        while (true) {
            long cellCount = 1;
            for (int k = 0; k < 3; k++) {
                dims[k] = (int) Math.min(1 << 20, Math.max(1, Math.floor((all[k + 3] - all[k]) / cell) + 1));
                cellCount *= dims[k];
            }
            if (cellCount <= 4L * faces + 64) {
                break;
            }
            cell *= 1.5; // keep the grid about as large as the mesh
        }
        double[] size = new double[3];
        for (int k = 0; k < 3; k++) {
            size[k] = Math.max((all[k + 3] - all[k]) / dims[k], 1e-300);
        }
        int cells = dims[0] * dims[1] * dims[2];
        int[] countPerCell = new int[cells + 1];
        int[][] range = new int[faces][];
        for (int t = 0; t < faces; t++) {
            int[] r = new int[6];
            for (int k = 0; k < 3; k++) {
                r[k] = cellOf(box[6 * t + k], all[k], size[k], dims[k]);
                r[k + 3] = cellOf(box[6 * t + 3 + k], all[k], size[k], dims[k]);
            }
            range[t] = r;
            forEachCell(r, dims, c -> countPerCell[c + 1]++);
        }
        for (int c = 0; c < cells; c++) {
            countPerCell[c + 1] += countPerCell[c];
        }
        int[] members = new int[countPerCell[cells]];
        int[] fill = countPerCell.clone();
        for (int t = 0; t < faces; t++) {
            final int face = t;
            forEachCell(range[t], dims, c -> members[fill[c]++] = face);
        }
        int reported = 0;
        for (int c = 0; c < cells && reported < limit; c++) {
            for (int i = countPerCell[c]; i < countPerCell[c + 1] && reported < limit; i++) {
                for (int j = i + 1; j < countPerCell[c + 1] && reported < limit; j++) {
                    int s = members[i], t = members[j];
                    if (Math.max(s, t) < first || !boxesOverlap(box, s, t) || firstCommonCell(range[s], range[t], dims) != c) {
                        continue;
                    }
                    if (meet(s, t)) {
                        report.accept(s, t);
                        reported++;
                    }
                }
            }
        }
    }

    private static int cellOf(double v, double origin, double size, int dim) {
        return (int) Math.max(0, Math.min(dim - 1, Math.floor((v - origin) / size)));
    }

    private static void forEachCell(int[] r, int[] dims, java.util.function.IntConsumer action) {
        for (int x = r[0]; x <= r[3]; x++) {
            for (int y = r[1]; y <= r[4]; y++) {
                for (int z = r[2]; z <= r[5]; z++) {
                    action.accept((x * dims[1] + y) * dims[2] + z);
                }
            }
        }
    }

    /** The lowest cell both faces are in: each pair is decided once, there. */
    private static int firstCommonCell(int[] a, int[] b, int[] dims) {
        int x = Math.max(a[0], b[0]), y = Math.max(a[1], b[1]), z = Math.max(a[2], b[2]);
        return (x * dims[1] + y) * dims[2] + z;
    }

    private static boolean boxesOverlap(double[] box, int s, int t) {
        for (int k = 0; k < 3; k++) {
            if (box[6 * s + k] > box[6 * t + 3 + k] || box[6 * t + k] > box[6 * s + 3 + k]) {
                return false;
            }
        }
        return true;
    }

    /** Whether faces s and t meet anywhere they are not meant to. */
    boolean meet(int s, int t) {
        int[] a = {f[3 * s], f[3 * s + 1], f[3 * s + 2]};
        int[] b = {f[3 * t], f[3 * t + 1], f[3 * t + 2]};
        int shared = 0;
        int[] sharedAtA = new int[3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                if (a[i] == b[j]) {
                    sharedAtA[shared++] = i;
                }
            }
        }
        if (shared == 3) {
            return true; // the same triangle twice
        }
        if (shared == 2) {
            int u = a[sharedAtA[0]], v = a[sharedAtA[1]];
            int apexA = a[3 - sharedAtA[0] - sharedAtA[1]];
            int apexB = b[0] != u && b[0] != v ? b[0] : b[1] != u && b[1] != v ? b[1] : b[2];
            if (ExactSigns.orient3d(p, a[0], a[1], a[2], apexB) != 0) {
                return false; // different planes meet only along the shared edge
            }
            int drop = dominantAxis(a[0], a[1], a[2]);
            return orient2d(u, v, apexA, drop) == orient2d(u, v, apexB, drop); // folded onto each other
        }
        if (shared == 1) {
            int v = a[sharedAtA[0]];
            int[] edgeA = opposite(a, v), edgeB = opposite(b, v);
            return segmentMeetsTriangle(edgeA[0], edgeA[1], b) || segmentMeetsTriangle(edgeB[0], edgeB[1], a);
        }
        for (int i = 0; i < 3; i++) {
            if (segmentMeetsTriangle(a[i], a[(i + 1) % 3], b) || segmentMeetsTriangle(b[i], b[(i + 1) % 3], a)) {
                return true;
            }
        }
        return false;
    }

    private static int[] opposite(int[] tri, int v) {
        int i = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
        return new int[] {tri[(i + 1) % 3], tri[(i + 2) % 3]};
    }

    /** Whether the closed segment q-r and the closed triangle tri have a point in common. */
    private boolean segmentMeetsTriangle(int q, int r, int[] tri) {
        int sq = ExactSigns.orient3d(p, tri[0], tri[1], tri[2], q);
        int sr = ExactSigns.orient3d(p, tri[0], tri[1], tri[2], r);
        if (sq == sr && sq != 0) {
            return false;
        }
        if (sq == 0 && sr == 0) {
            return coplanarSegmentMeetsTriangle(q, r, tri);
        }
        // The segment crosses the plane at one point; it is in the triangle when the segment's line
        // passes on the same side (or on) each of the triangle's edges.
        int s0 = ExactSigns.orient3d(p, q, r, tri[0], tri[1]);
        int s1 = ExactSigns.orient3d(p, q, r, tri[1], tri[2]);
        int s2 = ExactSigns.orient3d(p, q, r, tri[2], tri[0]);
        boolean noneNegative = s0 >= 0 && s1 >= 0 && s2 >= 0;
        boolean nonePositive = s0 <= 0 && s1 <= 0 && s2 <= 0;
        return noneNegative || nonePositive;
    }

    private boolean coplanarSegmentMeetsTriangle(int q, int r, int[] tri) {
        int drop = dominantAxis(tri[0], tri[1], tri[2]);
        if (inside(q, tri, drop) || inside(r, tri, drop)) {
            return true;
        }
        for (int i = 0; i < 3; i++) {
            if (segmentsMeet(q, r, tri[i], tri[(i + 1) % 3], drop)) {
                return true;
            }
        }
        return false;
    }

    private boolean inside(int q, int[] tri, int drop) {
        int s0 = orient2d(tri[0], tri[1], q, drop), s1 = orient2d(tri[1], tri[2], q, drop), s2 = orient2d(tri[2], tri[0], q, drop);
        return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
    }

    private boolean segmentsMeet(int a, int b, int c, int d, int drop) {
        int abc = orient2d(a, b, c, drop), abd = orient2d(a, b, d, drop);
        int cda = orient2d(c, d, a, drop), cdb = orient2d(c, d, b, drop);
        if (abc == 0 && abd == 0) {
            // Collinear: they meet when their extents along the line overlap.
            int k = (drop + 1) % 3;
            if (coordinate(a, k) == coordinate(b, k)) {
                k = (drop + 2) % 3;
            }
            double lo1 = Math.min(coordinate(a, k), coordinate(b, k)), hi1 = Math.max(coordinate(a, k), coordinate(b, k));
            double lo2 = Math.min(coordinate(c, k), coordinate(d, k)), hi2 = Math.max(coordinate(c, k), coordinate(d, k));
            return lo1 <= hi2 && lo2 <= hi1;
        }
        return abc * abd <= 0 && cda * cdb <= 0;
    }

    private double coordinate(int v, int k) {
        return p[3 * v + k];
    }

    /** The axis along which the triangle's normal is longest: dropping it projects without collapse. */
    private int dominantAxis(int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = Math.abs(uy * vz - uz * vy), ny = Math.abs(uz * vx - ux * vz), nz = Math.abs(ux * vy - uy * vx);
        return nx >= ny && nx >= nz ? 0 : ny >= nz ? 1 : 2;
    }

    private int orient2d(int a, int b, int c, int drop) {
        int i = (drop + 1) % 3, j = (drop + 2) % 3;
        return ExactSigns.orient2d(p[3 * a + i], p[3 * a + j], p[3 * b + i], p[3 * b + j], p[3 * c + i], p[3 * c + j]);
    }

    private String describe(int t) {
        StringBuilder sb = new StringBuilder();
        for (int c = 0; c < 3; c++) {
            int v = f[3 * t + c];
            sb.append(c == 0 ? "" : " ").append('(').append(p[3 * v]).append(", ").append(p[3 * v + 1]).append(", ")
                    .append(p[3 * v + 2]).append(')');
        }
        return sb.toString();
    }
}
