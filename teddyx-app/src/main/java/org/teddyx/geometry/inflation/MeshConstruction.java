package org.teddyx.geometry.inflation;

import org.teddyx.mesh.TriangleMesh;

/**
 * The polygonal mesh construction of the thesis (Section II, Illustration 19): the chordal points
 * are duplicated, one copy raised and one lowered by their heights; over every edge from a
 * boundary point to a chordal point an arc is drawn, a quarter of an ellipse standing on the
 * edge (one above the plane, one below), cut into {@code roundness + 1} straight pieces; adjacent
 * arcs are then stitched into strips of triangles, triangle by triangle of the flat figure. Where
 * a fan of terminal triangles meets its chordal point the arcs fold out like an opening umbrella.
 *
 * <p>Each arc projects onto its own flat edge, and every strip onto its own flat triangle, so the
 * upper surface is a height field over the flat figure and the lower one its mirror image: no
 * two faces can cross as long as the flat triangles do not, and the two surfaces meet only along
 * the stroke. Roundness 0 gives straight edges (the thesis's crystalline figure).
 */
public final class MeshConstruction {
    private final PlanarFigure figure;
    /** x, y and height of every point of the figure, three numbers a point (the inflation's spine). */
    private final double[] spine;
    private final int roundness;
    private final EdgeTable edges;
    private final int[] pointVertex;
    private final int[] arcStart;
    private final double[] cos;
    private final double[] sin;
    private double[] positions;
    private int vertexCount;
    private int[] faces;
    private int faceCount;

    private MeshConstruction(PlanarFigure figure, double[] spine, int roundness) {
        this.figure = figure;
        this.spine = spine;
        this.roundness = roundness;
        this.edges = EdgeTable.of(figure.triangles());
        this.pointVertex = new int[figure.pointCount()];
        this.arcStart = new int[edges.size()];
        // A quarter ellipse centred below the chordal point: at angle 0 on the boundary point, at a
        // right angle on the raised chordal point; roundness + 1 equal steps of angle.
        this.cos = new double[roundness + 2];
        this.sin = new double[roundness + 2];
        for (int i = 0; i <= roundness + 1; i++) {
            double angle = Math.PI / 2 * i / (roundness + 1);
            cos[i] = i == roundness + 1 ? 0 : Math.cos(angle);
            sin[i] = i == roundness + 1 ? 1 : Math.sin(angle);
        }
    }

    /**
     * The closed mesh of {@code figure} raised by its spine: point {@code p} at
     * ({@code spine[3p]}, {@code spine[3p + 1]}) in the plane (the figure's own point, or where the
     * B-spline smoothing moved it, which the caller has made sure leaves every triangle
     * counter-clockwise, as {@link FoldGuard} does), a chordal point {@code spine[3p + 2]} above
     * and below the plane, a boundary point in it.
     *
     * @param roundness the number of points inserted into each arc (0: straight edges)
     */
    public static TriangleMesh build(PlanarFigure figure, double[] spine, int roundness) {
        if (roundness < 0) {
            throw new IllegalArgumentException("roundness must be at least 0, got " + roundness);
        }
        if (spine.length != 3 * figure.pointCount()) {
            throw new IllegalArgumentException(spine.length / 3 + " spine points for " + figure.pointCount() + " points");
        }
        for (int p = 0; p < figure.pointCount(); p++) {
            double h = spine[3 * p + 2];
            if (figure.isChordal(p) ? !(h > 0) || !Double.isFinite(h) : h != 0) {
                throw new IllegalArgumentException((figure.isChordal(p) ? "chordal" : "boundary") + " point " + p
                        + " has height " + h);
            }
        }
        return new MeshConstruction(figure, spine, roundness).build();
    }

    private TriangleMesh build() {
        placeVertices();
        faces = new int[3 * countFaces()];
        for (int t = 0; t < figure.triangleCount(); t++) {
            stitch(t);
        }
        return new TriangleMesh(positions, faces);
    }

    /** Boundary points once, chordal points twice (raised, lowered), then the inner points of each arc. */
    private void placeVertices() {
        int arcs = 0;
        for (int e = 0; e < edges.size(); e++) {
            if (isArc(e)) {
                arcs++;
            }
        }
        int chordalCount = 0;
        for (int p = 0; p < figure.pointCount(); p++) {
            chordalCount += figure.isChordal(p) ? 1 : 0;
        }
        int total = figure.pointCount() + chordalCount + 2 * roundness * arcs;
        positions = new double[3 * total];
        for (int p = 0; p < figure.pointCount(); p++) {
            pointVertex[p] = vertexCount;
            add(spine[3 * p], spine[3 * p + 1], spine[3 * p + 2]);
            if (figure.isChordal(p)) {
                add(spine[3 * p], spine[3 * p + 1], -spine[3 * p + 2]);
            }
        }
        for (int e = 0; e < edges.size(); e++) {
            if (!isArc(e)) {
                continue;
            }
            int boundary = figure.isChordal(edges.low(e)) ? edges.high(e) : edges.low(e);
            int chordal = edges.low(e) + edges.high(e) - boundary;
            arcStart[e] = vertexCount;
            double bx = spine[3 * boundary], by = spine[3 * boundary + 1];
            double cx = spine[3 * chordal], cy = spine[3 * chordal + 1], h = spine[3 * chordal + 2];
            for (int side = 0; side < 2; side++) {
                double sign = side == 0 ? 1 : -1;
                for (int i = 1; i <= roundness; i++) {
                    add(cx + (bx - cx) * cos[i], cy + (by - cy) * cos[i], sign * h * sin[i]);
                }
            }
        }
    }

    private boolean isArc(int e) {
        return figure.isChordal(edges.low(e)) != figure.isChordal(edges.high(e));
    }

    private void add(double x, double y, double z) {
        positions[3 * vertexCount] = x;
        positions[3 * vertexCount + 1] = y;
        positions[3 * vertexCount + 2] = z;
        vertexCount++;
    }

    private int countFaces() {
        int count = 0;
        for (int t = 0; t < figure.triangleCount(); t++) {
            int chordal = 0;
            for (int c = 0; c < 3; c++) {
                chordal += figure.isChordal(figure.corner(t, c)) ? 1 : 0;
            }
            count += chordal == 3 ? 2 : 2 * (2 * roundness + 1);
        }
        return count;
    }

    /**
     * Vertex {@code i} of the arc from boundary point {@code boundary} to chordal point
     * {@code chordal} on side {@code side} (0 above, 1 below): 0 is the boundary point,
     * {@code roundness + 1} the chordal point's copy on that side; {@code start} is the arc's
     * first inner vertex, looked up once per flat triangle.
     */
    private int arc(int boundary, int chordal, int start, int side, int i) {
        if (i == 0) {
            return pointVertex[boundary];
        }
        if (i == roundness + 1) {
            return pointVertex[chordal] + side;
        }
        return start + side * roundness + i - 1;
    }

    /** The faces over and under flat triangle {@code t}, the lower ones turned the other way. */
    private void stitch(int t) {
        int a = figure.corner(t, 0), b = figure.corner(t, 1), c = figure.corner(t, 2);
        // Rotate the corners (keeping their counter-clockwise order) so that the chordal ones come last.
        for (int turn = 0; turn < 3 && !(figure.isChordal(c) && (figure.isChordal(b) || !figure.isChordal(a))); turn++) {
            int first = a;
            a = b;
            b = c;
            c = first;
        }
        for (int side = 0; side < 2; side++) {
            if (figure.isChordal(a)) {
                face(side, pointVertex[a] + side, pointVertex[b] + side, pointVertex[c] + side);
            } else if (figure.isChordal(b)) {
                stitchArcsFromOnePoint(side, a, b, c);
            } else {
                stitchArcsToOnePoint(side, a, b, c);
            }
        }
    }

    /**
     * Boundary point {@code p}, chordal points {@code c1}, {@code c2}: the arcs p-c1 and p-c2
     * leave the same point; a triangle at {@code p}, then a ladder of quadrilaterals up to the
     * axis edge c1-c2.
     */
    private void stitchArcsFromOnePoint(int side, int p, int c1, int c2) {
        int s1 = arcStart[edges.id(p, c1)], s2 = arcStart[edges.id(p, c2)];
        face(side, arc(p, c1, s1, side, 0), arc(p, c1, s1, side, 1), arc(p, c2, s2, side, 1));
        for (int i = 1; i <= roundness; i++) {
            quad(side, arc(p, c1, s1, side, i), arc(p, c1, s1, side, i + 1), arc(p, c2, s2, side, i + 1), arc(p, c2, s2, side, i));
        }
    }

    /**
     * Boundary points {@code p1}, {@code p2}, chordal point {@code c}: the arcs p1-c and p2-c meet
     * at the raised point; a ladder of quadrilaterals from the stroke edge p1-p2, then a triangle.
     */
    private void stitchArcsToOnePoint(int side, int p1, int p2, int c) {
        int s1 = arcStart[edges.id(p1, c)], s2 = arcStart[edges.id(p2, c)];
        for (int i = 0; i < roundness; i++) {
            quad(side, arc(p1, c, s1, side, i), arc(p2, c, s2, side, i), arc(p2, c, s2, side, i + 1), arc(p1, c, s1, side, i + 1));
        }
        face(side, arc(p1, c, s1, side, roundness), arc(p2, c, s2, side, roundness), arc(p1, c, s1, side, roundness + 1));
    }

    private void quad(int side, int v0, int v1, int v2, int v3) {
        face(side, v0, v1, v2);
        face(side, v0, v2, v3);
    }

    private void face(int side, int v0, int v1, int v2) {
        int at = 3 * faceCount++;
        faces[at] = v0;
        faces[at + 1] = side == 0 ? v1 : v2;
        faces[at + 2] = side == 0 ? v2 : v1;
    }
}
