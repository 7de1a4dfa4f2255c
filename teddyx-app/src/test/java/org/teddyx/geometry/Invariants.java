package org.teddyx.geometry;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.chordal.AxisEdge;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.triangulation.Triangle;

/**
 * Independent checks of the 2D pipeline's results, by brute force and exact predicates. Each
 * returns null when the property holds, or says how it fails.
 */
public final class Invariants {
    private Invariants() {}

    /**
     * The triangles cover the polygon (points 0 .. boundary-1 in order) exactly: every triangle is
     * strictly counter-clockwise, every directed edge is used once, every interior edge has its
     * twin, and the edges without a twin are exactly the polygon's edges, each once, run the
     * polygon's counter-clockwise way. Then the triangles' indicator functions sum to the
     * polygon's winding number, 1 inside and 0 outside, and with no negative triangle none overlap.
     */
    public static String coversPolygonExactly(List<Point2> pts, int boundary, List<Triangle> tris) {
        Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < tris.size(); t++) {
            Triangle tr = tris.get(t);
            Point2 a = pts.get(tr.a()), b = pts.get(tr.b()), c = pts.get(tr.c());
            if (Predicates.orient2d(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()) <= 0) {
                return "triangle " + t + " " + tr + " is not strictly counter-clockwise";
            }
            for (int i = 0; i < 3; i++) {
                long k = key(tr.corner(i), tr.corner((i + 1) % 3));
                if (directed.put(k, t) != null) {
                    return "directed edge " + tr.corner(i) + "->" + tr.corner((i + 1) % 3) + " is used twice";
                }
            }
        }
        int ccwSign = polygonOrientation(pts, boundary);
        int boundaryEdges = 0;
        for (long k : directed.keySet()) {
            int u = (int) (k >>> 32), v = (int) k;
            if (directed.containsKey(key(v, u))) {
                continue;
            }
            boolean polygonEdge = u < boundary && v < boundary
                    && (ccwSign > 0 ? v == (u + 1) % boundary : u == (v + 1) % boundary);
            if (!polygonEdge) {
                return "edge " + u + "->" + v + " has no twin and is not a polygon edge";
            }
            boundaryEdges++;
        }
        if (boundaryEdges != boundary) {
            return boundaryEdges + " of the polygon's " + boundary + " edges are present";
        }
        return null;
    }

    /** Every interior edge is locally Delaunay (exact in-circle test). */
    public static String locallyDelaunay(List<Point2> pts, List<Triangle> tris) {
        Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < tris.size(); t++) {
            for (int i = 0; i < 3; i++) {
                directed.put(key(tris.get(t).corner(i), tris.get(t).corner((i + 1) % 3)), t);
            }
        }
        for (int t = 0; t < tris.size(); t++) {
            Triangle tr = tris.get(t);
            for (int i = 0; i < 3; i++) {
                int a = tr.corner(i), b = tr.corner((i + 1) % 3), c = tr.corner((i + 2) % 3);
                Integer u = directed.get(key(b, a));
                if (u == null) {
                    continue;
                }
                Triangle o = tris.get(u);
                int d = o.a() + o.b() + o.c() - a - b;
                Point2 pa = pts.get(a), pb = pts.get(b), pc = pts.get(c), pd = pts.get(d);
                if (Predicates.incircle(pa.x(), pa.y(), pb.x(), pb.y(), pc.x(), pc.y(), pd.x(), pd.y()) > 0) {
                    return "edge " + a + "-" + b + " is not locally Delaunay (" + d + " inside the circle of " + tr + ")";
                }
            }
        }
        return null;
    }

    /** True when some interior edge's quadrilateral has its four corners on one circle (the CDT is not unique). */
    public static boolean hasCocircularQuadrilateral(List<Point2> pts, List<Triangle> tris) {
        Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < tris.size(); t++) {
            for (int i = 0; i < 3; i++) {
                directed.put(key(tris.get(t).corner(i), tris.get(t).corner((i + 1) % 3)), t);
            }
        }
        for (Triangle tr : tris) {
            for (int i = 0; i < 3; i++) {
                int a = tr.corner(i), b = tr.corner((i + 1) % 3), c = tr.corner((i + 2) % 3);
                Integer u = directed.get(key(b, a));
                if (u != null) {
                    Triangle o = tris.get(u);
                    int d = o.a() + o.b() + o.c() - a - b;
                    Point2 pa = pts.get(a), pb = pts.get(b), pc = pts.get(c), pd = pts.get(d);
                    if (Predicates.incircle(pa.x(), pa.y(), pb.x(), pb.y(), pc.x(), pc.y(), pd.x(), pd.y()) == 0) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /** The edges form a tree on the given nodes: one fewer edge than nodes, and connected. */
    public static String isTree(int nodeCount, List<Integer> nodes, List<AxisEdge> edges) {
        if (edges.size() != nodeCount - 1) {
            return edges.size() + " edges on " + nodeCount + " nodes";
        }
        Map<Integer, Integer> parent = new HashMap<>();
        for (int v : nodes) {
            parent.put(v, v);
        }
        for (AxisEdge e : edges) {
            if (!parent.containsKey(e.from()) || !parent.containsKey(e.to())) {
                return "edge " + e + " leaves the node set";
            }
            int a = find(parent, e.from()), b = find(parent, e.to());
            if (a == b) {
                return "edge " + e + " closes a cycle";
            }
            parent.put(a, b);
        }
        return null;
    }

    private static int find(Map<Integer, Integer> parent, int v) {
        while (parent.get(v) != v) {
            v = parent.get(v);
        }
        return v;
    }

    /** +1 when points 0 .. n-1 run counter-clockwise (x right, y up): the sign at the lowest point. */
    public static int polygonOrientation(List<Point2> pts, int n) {
        int low = 0;
        for (int i = 1; i < n; i++) {
            Point2 p = pts.get(i), l = pts.get(low);
            if (p.x() < l.x() || (p.x() == l.x() && p.y() < l.y())) {
                low = i;
            }
        }
        Point2 a = pts.get((low + n - 1) % n), b = pts.get(low), c = pts.get((low + 1) % n);
        return Predicates.orient2d(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
    }

    private static long key(int u, int v) {
        return ((long) u << 32) | (v & 0xffffffffL);
    }
}
