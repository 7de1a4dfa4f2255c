package org.teddyx.testing;

import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.teddyx.mesh.TriangleMesh;

/**
 * The part of an edited figure that an operation changed, found by comparing it with the figure
 * before, not from anything the operation reports: a vertex is edited when no vertex of the
 * figure before stood exactly where it stands, and a face when one of its corners is. Measures,
 * as the figure-quality bounds are stated, the dihedral angles on the edges of the edited faces
 * (those where they meet the figure left as it was included) and the smallest angles of the
 * edited faces.
 *
 * @param faces how many faces are edited
 * @param dihedralP99 the 99th percentile (nearest rank) of the dihedral angle over their edges, degrees
 * @param dihedralMax the largest of them, degrees
 * @param minAngleP5 the 5th percentile of the edited faces' smallest angles, degrees
 * @param foreignKeptFaces how many faces with no edited corner are not faces of the figure before, corner for corner
 *        (0 when the operation left everything outside its region exactly as it was)
 */
public record EditedRegion(int faces, double dihedralP99, double dihedralMax, double minAngleP5, int foreignKeptFaces) {
    /** The region of {@code after} edited from {@code before}. */
    public static EditedRegion of(TriangleMesh before, TriangleMesh after) {
        Set<Point> old = new HashSet<>();
        for (int v = 0; v < before.vertexCount(); v++) {
            old.add(new Point(before.x(v), before.y(v), before.z(v)));
        }
        int n = after.vertexCount();
        boolean[] edited = new boolean[n];
        for (int v = 0; v < n; v++) {
            edited[v] = !old.contains(new Point(after.x(v), after.y(v), after.z(v)));
        }
        int faces = after.triangleCount();
        boolean[] editedFace = new boolean[faces];
        int count = 0;
        double[] small = new double[faces];
        Set<String> afterFaces = new HashSet<>();
        for (int t = 0; t < faces; t++) {
            editedFace[t] = edited[after.corner(t, 0)] || edited[after.corner(t, 1)] || edited[after.corner(t, 2)];
            if (editedFace[t]) {
                small[count++] = smallestAngle(after, t);
            } else {
                afterFaces.add(key(after, t));
            }
        }
        Map<Long, Integer> open = new HashMap<>();
        double[] dihedral = new double[3 * faces];
        int edges = 0;
        for (int t = 0; t < faces; t++) {
            for (int k = 0; k < 3; k++) {
                int a = after.corner(t, k), b = after.corner(t, (k + 1) % 3);
                long edge = Math.min(a, b) * (long) n + Math.max(a, b);
                Integer other = open.remove(edge);
                if (other == null) {
                    open.put(edge, t);
                } else if (editedFace[t] || editedFace[other]) {
                    dihedral[edges++] = angle(normal(after, t), normal(after, other));
                }
            }
        }
        Set<String> beforeFaces = new HashSet<>();
        for (int t = 0; t < before.triangleCount(); t++) {
            beforeFaces.add(key(before, t));
        }
        int foreign = 0;
        for (String k : afterFaces) {
            foreign += beforeFaces.contains(k) ? 0 : 1;
        }
        double[] d = Arrays.copyOf(dihedral, edges), s = Arrays.copyOf(small, count);
        Arrays.sort(d);
        Arrays.sort(s);
        return new EditedRegion(count, rank(d, 0.99), edges == 0 ? 0 : d[edges - 1], rank(s, 0.05), foreign);
    }

    private record Point(double x, double y, double z) {}

    private static String key(TriangleMesh m, int t) {
        StringBuilder b = new StringBuilder();
        int start = 0;
        // The same face starting at its least corner's position, in its own order.
        String[] corners = new String[3];
        for (int k = 0; k < 3; k++) {
            int v = m.corner(t, k);
            corners[k] = Double.doubleToLongBits(m.x(v)) + ":" + Double.doubleToLongBits(m.y(v)) + ":" + Double.doubleToLongBits(m.z(v));
        }
        for (int k = 1; k < 3; k++) {
            if (corners[k].compareTo(corners[start]) < 0) {
                start = k;
            }
        }
        for (int k = 0; k < 3; k++) {
            b.append(corners[(start + k) % 3]).append('|');
        }
        return b.toString();
    }

    private static double rank(double[] sorted, double share) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        return sorted[(int) Math.min(sorted.length - 1, Math.max(0, Math.ceil(share * sorted.length) - 1))];
    }

    private static double smallestAngle(TriangleMesh m, int t) {
        double smallest = 180;
        for (int k = 0; k < 3; k++) {
            int a = m.corner(t, k), b = m.corner(t, (k + 1) % 3), c = m.corner(t, (k + 2) % 3);
            double[] u = {m.x(b) - m.x(a), m.y(b) - m.y(a), m.z(b) - m.z(a)};
            double[] w = {m.x(c) - m.x(a), m.y(c) - m.y(a), m.z(c) - m.z(a)};
            smallest = Math.min(smallest, angle(u, w));
        }
        return smallest;
    }

    private static double[] normal(TriangleMesh m, int t) {
        int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
        double ux = m.x(b) - m.x(a), uy = m.y(b) - m.y(a), uz = m.z(b) - m.z(a);
        double wx = m.x(c) - m.x(a), wy = m.y(c) - m.y(a), wz = m.z(c) - m.z(a);
        return new double[] {uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx};
    }

    /** The angle between two vectors, degrees, by atan2 of the cross and dot products (exact near 0 and 180). */
    private static double angle(double[] u, double[] w) {
        double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
        return Math.toDegrees(Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), u[0] * w[0] + u[1] * w[1] + u[2] * w[2]));
    }
}
