package org.teddyx.geometry.chordal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.TriangleAdjacency;
import org.teddyx.geometry.triangulation.Triangulation;

/**
 * The initial chordal axis of a triangulated stroke (thesis Section II, Illustration 16), a tree:
 * the midpoint of every interior edge; for each terminal triangle its tip (the point where its
 * two external edges meet) joined to the midpoint of its interior edge; for each sleeve the two
 * midpoints of its interior edges joined; for each junction its centroid joined to the midpoints
 * of its three edges. A polygon that is a single triangle has its centroid alone.
 *
 * @param points the axis points
 * @param edges the tree's edges
 * @param terminals the points that end a limb (tips of terminal triangles, leaves of the tree)
 * @param junctions the centroids of junction triangles, where limbs meet
 */
public record ChordalAxis(List<Point2> points, List<AxisEdge> edges, List<Integer> terminals, List<Integer> junctions) {
    public ChordalAxis {
        points = List.copyOf(points);
        edges = List.copyOf(edges);
        terminals = List.copyOf(terminals);
        junctions = List.copyOf(junctions);
    }

    /** The initial (unpruned) chordal axis of a triangulation of a simple polygon. */
    public static ChordalAxis of(Triangulation triangulation) {
        int[] tri = triangulation.flatTriangles();
        int[] nbr = TriangleAdjacency.neighbors(tri);
        TriangleKind[] kinds = TriangleKind.classify(nbr);
        List<Point2> pts = triangulation.points();
        List<Point2> nodes = new ArrayList<>();
        List<AxisEdge> edges = new ArrayList<>();
        List<Integer> terminals = new ArrayList<>();
        List<Integer> junctions = new ArrayList<>();
        Map<Long, Integer> midpoints = new HashMap<>();
        for (int t = 0; t < kinds.length; t++) {
            Triangle tr = triangulation.triangles().get(t);
            switch (kinds[t]) {
                case SOLE -> {
                    nodes.add(Geometry.centroid(pts, tr));
                    terminals.add(nodes.size() - 1);
                }
                case TERMINAL -> {
                    int inner = interiorCorners(nbr, t)[0];
                    int tip = tri[3 * t + (inner + 2) % 3];
                    nodes.add(pts.get(tip));
                    int tipNode = nodes.size() - 1;
                    terminals.add(tipNode);
                    edges.add(new AxisEdge(tipNode, midpoint(tri, t, inner, pts, nodes, midpoints)));
                }
                case SLEEVE -> {
                    int[] inner = interiorCorners(nbr, t);
                    edges.add(new AxisEdge(midpoint(tri, t, inner[0], pts, nodes, midpoints),
                            midpoint(tri, t, inner[1], pts, nodes, midpoints)));
                }
                case JUNCTION -> {
                    nodes.add(Geometry.centroid(pts, tr));
                    int centroid = nodes.size() - 1;
                    junctions.add(centroid);
                    for (int i = 0; i < 3; i++) {
                        edges.add(new AxisEdge(centroid, midpoint(tri, t, i, pts, nodes, midpoints)));
                    }
                }
                default -> throw new IllegalStateException("unknown triangle kind " + kinds[t]);
            }
        }
        return new ChordalAxis(nodes, edges, terminals, junctions);
    }

    /** The corners of t whose edges are interior (have a neighbour), in corner order. */
    static int[] interiorCorners(int[] nbr, int t) {
        int count = 0;
        int[] out = new int[3];
        for (int i = 0; i < 3; i++) {
            if (nbr[3 * t + i] >= 0) {
                out[count++] = i;
            }
        }
        return java.util.Arrays.copyOf(out, count);
    }

    private static int midpoint(int[] tri, int t, int corner, List<Point2> pts, List<Point2> nodes,
            Map<Long, Integer> midpoints) {
        int a = tri[3 * t + corner], b = tri[3 * t + (corner + 1) % 3];
        return midpoints.computeIfAbsent(Geometry.edgeKey(a, b), k -> {
            nodes.add(Geometry.midpoint(pts.get(a), pts.get(b)));
            return nodes.size() - 1;
        });
    }
}
