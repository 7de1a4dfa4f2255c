package org.teddyx.geometry.inflation;

import org.teddyx.geometry.predicates.Predicates;

/**
 * Checks that a {@link PlanarFigure} is one the mesh construction turns into a closed surface,
 * and says where it is not: the boundary points form the rim of a triangulated disk and the
 * chordal points lie inside it. Were a rim edge to end at a chordal point, the raised and the
 * lowered copies of that point would leave a slit; were an inner edge to join two boundary
 * points, the upper and the lower surface would touch along it.
 */
final class PlanarFigureCheck {
    private PlanarFigureCheck() {}

    static void check(double[] xy, boolean[] chordal, int[] triangles, int[] axisEdges) {
        int n = chordal.length;
        if (xy.length != 2 * n) {
            throw new IllegalArgumentException("xy has " + xy.length + " coordinates for " + n + " points");
        }
        for (int i = 0; i < xy.length; i++) {
            if (!Double.isFinite(xy[i])) {
                throw new IllegalArgumentException("point " + (i / 2) + " has a non-finite coordinate " + xy[i]);
            }
        }
        if (triangles.length % 3 != 0 || triangles.length == 0) {
            throw new IllegalArgumentException("triangles length " + triangles.length + " is not a positive multiple of 3");
        }
        if (axisEdges.length % 2 != 0) {
            throw new IllegalArgumentException("axis edges length " + axisEdges.length + " is odd");
        }
        int[] useCount = new int[n];
        for (int t = 0; t < triangles.length / 3; t++) {
            int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
            for (int p : new int[] {a, b, c}) {
                if (p < 0 || p >= n) {
                    throw new IllegalArgumentException("triangle " + t + " refers to point " + p + " of " + n);
                }
                useCount[p]++;
            }
            if (a == b || b == c || c == a) {
                throw new IllegalArgumentException("triangle " + t + " repeats a point: " + a + ", " + b + ", " + c);
            }
            if (orientation(xy, a, b, c) <= 0) {
                throw new IllegalArgumentException("triangle " + t + " " + where(xy, a, b, c)
                        + " is not counter-clockwise (twice its signed area is " + cross(xy, a, b, c) + ")");
            }
            if (!chordal[a] && !chordal[b] && !chordal[c]) {
                throw new IllegalArgumentException("triangle " + t + " " + where(xy, a, b, c)
                        + " has no chordal point");
            }
        }
        for (int p = 0; p < n; p++) {
            if (useCount[p] == 0) {
                throw new IllegalArgumentException((chordal[p] ? "chordal" : "boundary") + " point " + p
                        + " (" + xy[2 * p] + ", " + xy[2 * p + 1] + ") is in no triangle");
            }
        }
        EdgeTable edges = EdgeTable.of(triangles);
        int[] rimDegree = new int[n];
        for (int e = 0; e < edges.size(); e++) {
            int a = edges.low(e), b = edges.high(e);
            int k = edges.triangles(e);
            if (k > 2) {
                throw new IllegalArgumentException("edge " + a + "-" + b + " " + where(xy, a, b) + " is in " + k + " triangles");
            }
            if (edges.sameDirection(e)) {
                throw new IllegalArgumentException("edge " + a + "-" + b + " " + where(xy, a, b)
                        + " runs the same way in both its triangles");
            }
            boolean rim = k == 1;
            boolean betweenBoundaryPoints = !chordal[a] && !chordal[b];
            if (rim && !betweenBoundaryPoints) {
                throw new IllegalArgumentException("rim edge " + a + "-" + b + " " + where(xy, a, b)
                        + " ends at a chordal point");
            }
            if (!rim && betweenBoundaryPoints) {
                throw new IllegalArgumentException("inner edge " + a + "-" + b + " " + where(xy, a, b)
                        + " joins two boundary points");
            }
            if (rim) {
                rimDegree[a]++;
                rimDegree[b]++;
            }
        }
        for (int p = 0; p < n; p++) {
            if (!chordal[p] && rimDegree[p] != 2) {
                throw new IllegalArgumentException("boundary point " + p + " (" + xy[2 * p] + ", " + xy[2 * p + 1]
                        + ") is on " + rimDegree[p] + " rim edges, not 2");
            }
        }
        for (int e = 0; e < axisEdges.length / 2; e++) {
            int a = axisEdges[2 * e], b = axisEdges[2 * e + 1];
            if (a < 0 || a >= n || b < 0 || b >= n || !chordal[a] || !chordal[b] || a == b) {
                throw new IllegalArgumentException("axis edge " + e + " (" + a + ", " + b + ") does not join two chordal points");
            }
            if (edges.id(a, b) < 0) {
                throw new IllegalArgumentException("axis edge " + e + " " + a + "-" + b + " " + where(xy, a, b)
                        + " is not an edge of the triangulation");
            }
        }
    }

    /** The exact orientation of triangle a, b, c: +1 counter-clockwise, 0 degenerate, -1 clockwise. */
    static int orientation(double[] xy, int a, int b, int c) {
        return Predicates.orient2d(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], xy[2 * c], xy[2 * c + 1]);
    }

    /** Twice the signed area of triangle a, b, c (for messages: its sign is not exact). */
    static double cross(double[] xy, int a, int b, int c) {
        return (xy[2 * b] - xy[2 * a]) * (xy[2 * c + 1] - xy[2 * a + 1])
                - (xy[2 * b + 1] - xy[2 * a + 1]) * (xy[2 * c] - xy[2 * a]);
    }

    private static String where(double[] xy, int... points) {
        StringBuilder sb = new StringBuilder();
        for (int p : points) {
            sb.append(sb.length() == 0 ? "" : " ").append('(').append(xy[2 * p]).append(", ").append(xy[2 * p + 1]).append(')');
        }
        return sb.toString();
    }
}
