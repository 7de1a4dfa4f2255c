package org.teddyx.geometry.chordal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.TriangleAdjacency;
import org.teddyx.geometry.triangulation.Triangulation;

/**
 * Prunes the chordal axis, fans the terminal polygons and splits the rest along the pruned axis
 * (thesis Section II, Illustrations 17 and 18, after Igarashi's Teddy, SIGGRAPH 1999, 4.2).
 *
 * <p>From each terminal triangle, triangles are merged into a terminal polygon across its
 * current interior edge while the circle having that edge as diameter contains every point of
 * the triangles merged so far. Merging stops (a) when a point lies outside the circle: the
 * polygon is fanned from the midpoint of that edge, which becomes a terminal point of the axis;
 * or (b) when the next triangle is a junction: the edge is removed, the polygon is fanned about
 * the junction's centroid, and the rest of the junction (the junction quadrilateral) is split
 * into two triangles. The sleeve and junction triangles left are then split along the pruned
 * axis: a sleeve into the small triangle at its apex and two triangles of the trapezoid beneath
 * (the diagonal chosen by the in-circle test), a junction into two triangles per remaining side.
 *
 * <p>Beyond the thesis: a fan is only used when all its triangles keep their orientation (the
 * polygon is star-shaped from the fan's centre); otherwise the last merged triangle is given
 * back and the fan is made one step earlier. A fan of the terminal triangle alone from the
 * midpoint of its interior edge is always valid, so every terminal gets one. When two terminals
 * merge towards each other along a limb without junction, they stop at the same edge.
 */
public final class Pruning {
    private final List<Point2> pts;
    private final int n;
    private final int[] tri;
    private final int[] nbr;
    private final TriangleKind[] kinds;
    private final int ccw;
    private final int[] owner;
    private final List<Fan> fans = new ArrayList<>();
    private final Map<Long, Fan> fanAtEdge = new HashMap<>();

    /**
     * A terminal polygon's fan: its centre (the midpoint of {@code edge} or, at a junction, the
     * junction's centroid), the boundary chain it fans (stroke point indices, from one end of the
     * edge to the other) and the merged triangles it replaces.
     */
    public record Fan(Point2 center, int edgeFrom, int edgeTo, List<Integer> chain, List<Integer> merged,
            int junction) {
        /** True when the fan is centred on a junction's centroid (case b). */
        public boolean atJunction() {
            return junction >= 0;
        }
    }

    /** The final triangulation and the fans that made it, for pictures. */
    public record Result(ChordalTriangulation triangulation, List<Fan> fans) { }

    private Pruning(Triangulation t) {
        pts = t.points();
        n = pts.size();
        tri = t.flatTriangles();
        nbr = TriangleAdjacency.neighbors(tri);
        kinds = TriangleKind.classify(nbr);
        owner = new int[kinds.length];
        java.util.Arrays.fill(owner, -1);
        ccw = strokeRunsCounterClockwise() ? 1 : -1;
    }

    /** Prunes, fans and splits the triangulation of a simple polygon (its points in stroke order). */
    public static Result of(Triangulation triangulation) {
        return new Pruning(triangulation).run();
    }

    private Result run() {
        if (kinds.length == 1) {
            return sole();
        }
        for (int t = 0; t < kinds.length; t++) {
            if (kinds[t] == TriangleKind.TERMINAL) {
                merge(t);
            }
        }
        return new Assembly().build();
    }

    // ---- merging -----------------------------------------------------------------------------

    /** Grows the terminal polygon of terminal triangle t and records its fan. */
    private void merge(int terminal) {
        List<Integer> merged = new ArrayList<>();
        List<Integer> edgeCorners = new ArrayList<>();  // corner (3t + i) of the interior edge each step leaves by
        merged.add(terminal);
        owner[terminal] = terminal;
        int edge = 3 * terminal + ChordalAxis.interiorCorners(nbr, terminal)[0];
        edgeCorners.add(edge);
        int junction = -1;
        while (true) {
            int next = nbr[edge];
            if (owner[next] >= 0 || kinds[next] == TriangleKind.TERMINAL || !circleHoldsAll(edge, merged)) {
                break;
            }
            if (kinds[next] == TriangleKind.JUNCTION) {
                junction = next;
                break;
            }
            merged.add(next);
            owner[next] = terminal;
            edge = otherInteriorCorner(next, edge);
            edgeCorners.add(edge);
        }
        // Make the fan, giving triangles back while it would fold over itself.
        while (true) {
            int e = edgeCorners.get(edgeCorners.size() - 1);
            int p = tri[e], q = tri[TriangleAdjacency.next(e)];
            List<Integer> chain = chain(q, p);
            if (junction >= 0) {
                Point2 c = Geometry.centroid(pts, triangle(junction));
                if (fansValidly(c, chain)) {
                    record(new Fan(c, p, q, chain, List.copyOf(merged), junction));
                    return;
                }
                junction = -1;
            }
            Point2 m = Geometry.midpoint(pts.get(p), pts.get(q));
            if (fansValidly(m, chain) || merged.size() == 1) {
                record(new Fan(m, p, q, chain, List.copyOf(merged), -1));
                return;
            }
            owner[merged.remove(merged.size() - 1)] = -1;
            edgeCorners.remove(edgeCorners.size() - 1);
        }
    }

    private void record(Fan fan) {
        fans.add(fan);
        fanAtEdge.put(Geometry.edgeKey(fan.edgeFrom(), fan.edgeTo()), fan);
    }

    /** True when the circle with the edge at corner e as diameter holds every point of the merged triangles. */
    private boolean circleHoldsAll(int e, List<Integer> merged) {
        Point2 a = pts.get(tri[e]), b = pts.get(tri[TriangleAdjacency.next(e)]);
        for (int t : merged) {
            for (int i = 0; i < 3; i++) {
                Point2 p = pts.get(tri[3 * t + i]);
                if (Predicates.inDiametralCircle(a.x(), a.y(), b.x(), b.y(), p.x(), p.y()) < 0) {
                    return false;
                }
            }
        }
        return true;
    }

    /** The interior edge of sleeve s other than the one it was entered by (corner e of the previous triangle). */
    private int otherInteriorCorner(int s, int e) {
        int from = tri[e], to = tri[TriangleAdjacency.next(e)];
        for (int i : ChordalAxis.interiorCorners(nbr, s)) {
            int a = tri[3 * s + i], b = tri[3 * s + (i + 1) % 3];
            if (!(a == to && b == from)) {
                return 3 * s + i;
            }
        }
        throw new IllegalStateException("sleeve " + s + " has one interior edge");
    }

    /**
     * The stroke points from q round to p on the side of the merged polygon (it lies left of the
     * edge p -> q, and the polygon's boundary runs counter-clockwise from q back to p).
     */
    private List<Integer> chain(int q, int p) {
        List<Integer> out = new ArrayList<>();
        int v = q;
        out.add(v);
        while (v != p) {
            v = Math.floorMod(v + ccw, n);
            out.add(v);
        }
        return out;
    }

    private boolean fansValidly(Point2 c, List<Integer> chain) {
        for (int i = 0; i + 1 < chain.size(); i++) {
            Point2 a = pts.get(chain.get(i)), b = pts.get(chain.get(i + 1));
            if (Predicates.orient2d(c.x(), c.y(), a.x(), a.y(), b.x(), b.y()) <= 0) {
                return false;
            }
        }
        return true;
    }

    private Triangle triangle(int t) {
        return new Triangle(tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
    }

    /** True when the stroke's points run counter-clockwise (x right, y up) about its interior. */
    private boolean strokeRunsCounterClockwise() {
        // Triangles are counter-clockwise; an external edge a -> b of one runs the stroke's way.
        for (int c = 0; c < tri.length; c++) {
            if (nbr[c] < 0) {
                int a = tri[c], b = tri[TriangleAdjacency.next(c)];
                return b == (a + 1) % n;
            }
        }
        throw new IllegalStateException("a triangulation of a polygon has external edges");
    }

    private Result sole() {
        List<Point2> points = new ArrayList<>(pts);
        points.add(Geometry.centroid(pts, triangle(0)));
        List<Triangle> out = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            out.add(new Triangle(3, tri[i], tri[(i + 1) % 3]));
        }
        return new Result(new ChordalTriangulation(points, 3, out, List.of(), List.of(3), List.of()), List.of());
    }

    // ---- the final triangulation ------------------------------------------------------------

    /** Builds the points, triangles and axis once every terminal has its fan. */
    private final class Assembly {
        private final List<Point2> points = new ArrayList<>(pts);
        private final List<Triangle> out = new ArrayList<>();
        private final List<AxisEdge> axis = new ArrayList<>();
        private final List<Integer> junctions = new ArrayList<>();
        private final Map<Long, Integer> midpoints = new HashMap<>();
        private final Map<Integer, Integer> centroids = new HashMap<>();

        Result build() {
            for (Fan fan : fans) {
                int center = fan.atJunction() ? centroid(fan.junction()) : midpoint(fan.edgeFrom(), fan.edgeTo());
                for (int i = 0; i + 1 < fan.chain().size(); i++) {
                    out.add(new Triangle(center, fan.chain().get(i), fan.chain().get(i + 1)));
                }
            }
            for (int t = 0; t < kinds.length; t++) {
                if (owner[t] >= 0) {
                    continue;
                }
                if (kinds[t] == TriangleKind.SLEEVE) {
                    splitSleeve(t);
                } else if (kinds[t] == TriangleKind.JUNCTION) {
                    splitJunction(t);
                }
            }
            return new Result(new ChordalTriangulation(points, n, out, axis, leaves(), junctions), List.copyOf(fans));
        }

        /** Sleeve (u, v, w) with external edge u-v: apex triangle (m1, w, m2) and the trapezoid u, v, m1, m2. */
        private void splitSleeve(int s) {
            int ext = 0;
            while (nbr[3 * s + ext] >= 0) {
                ext++;
            }
            int u = tri[3 * s + ext], v = tri[3 * s + (ext + 1) % 3], w = tri[3 * s + (ext + 2) % 3];
            int m1 = midpoint(v, w), m2 = midpoint(w, u);
            out.add(new Triangle(m1, w, m2));
            Point2 pu = points.get(u), pv = points.get(v), p1 = points.get(m1), p2 = points.get(m2);
            if (Predicates.incircle(pu.x(), pu.y(), pv.x(), pv.y(), p1.x(), p1.y(), p2.x(), p2.y()) > 0) {
                out.add(new Triangle(u, v, m2));
                out.add(new Triangle(v, m1, m2));
            } else {
                out.add(new Triangle(u, v, m1));
                out.add(new Triangle(u, m1, m2));
            }
            axis.add(new AxisEdge(m1, m2));
        }

        /** Junction (v0, v1, v2) with centroid c: two triangles per side not fanned into, split at its midpoint. */
        private void splitJunction(int j) {
            int c = centroid(j);
            for (int i = 0; i < 3; i++) {
                int a = tri[3 * j + i], b = tri[3 * j + (i + 1) % 3];
                Fan fan = fanAtEdge.get(Geometry.edgeKey(a, b));
                if (fan != null && fan.junction() == j) {
                    continue;  // the fan about c covers (a, b, c)
                }
                int m = midpoint(a, b);
                out.add(new Triangle(a, m, c));
                out.add(new Triangle(m, b, c));
                axis.add(new AxisEdge(c, m));
            }
        }

        private int midpoint(int a, int b) {
            return midpoints.computeIfAbsent(Geometry.edgeKey(a, b), k -> {
                points.add(Geometry.midpoint(pts.get(a), pts.get(b)));
                return points.size() - 1;
            });
        }

        private int centroid(int j) {
            return centroids.computeIfAbsent(j, k -> {
                points.add(Geometry.centroid(pts, triangle(j)));
                junctions.add(points.size() - 1);
                return points.size() - 1;
            });
        }

        private List<Integer> leaves() {
            int[] degree = new int[points.size()];
            for (AxisEdge e : axis) {
                degree[e.from()]++;
                degree[e.to()]++;
            }
            List<Integer> out = new ArrayList<>();
            for (int p = n; p < points.size(); p++) {
                if (degree[p] <= 1) {
                    out.add(p);
                }
            }
            return out;
        }
    }
}
