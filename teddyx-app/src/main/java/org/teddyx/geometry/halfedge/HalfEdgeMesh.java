package org.teddyx.geometry.halfedge;

import java.util.Arrays;
import org.teddyx.mesh.TriangleMesh;

/**
 * A closed triangle mesh as a half-edge structure (thesis Section III, after the
 * doubly-connected edge list of its reference [11]): every half-edge runs one way along an edge
 * of one triangle, knows the vertex it points to, its twin running the other way, the next
 * half-edge counter-clockwise in its triangle, and its triangle.
 *
 * <p>Handles are plain ints into flat arrays. Half-edges come in pairs, so the twin of {@code h}
 * is {@code h ^ 1} and edge {@code e} owns half-edges {@code 2e} and {@code 2e + 1}. The origin
 * of a half-edge is the target of its twin. The mutators ({@link #flip}, {@link #split},
 * {@link #collapse}) keep the mesh closed and manifold when their preconditions
 * ({@link #isFlipOk}, {@link #isCollapseOk}) hold; a collapse leaves deleted slots behind until
 * {@link #compact}. {@link #validate} checks every invariant; tests call it after each operation.
 *
 * <p>This is a mutable structure for the algorithms that edit a figure (refinement, sculpting);
 * {@link #toTriangleMesh} gives the immutable value that crosses package boundaries.
 */
public final class HalfEdgeMesh {
    private double[] position;
    private int[] vertexHalfEdge;
    private boolean[] vertexDeleted;
    private int vertexSlots;

    private int[] faceHalfEdge;
    private boolean[] faceDeleted;
    private int faceSlots;

    private int[] target;
    private int[] next;
    private int[] face;
    private boolean[] edgeDeleted;
    private int edgeSlots;

    private int deletedVertices;
    private int deletedFaces;
    private int deletedEdges;

    HalfEdgeMesh(double[] position, int[] vertexHalfEdge, int[] faceHalfEdge, int[] target, int[] next, int[] face) {
        this.position = position;
        this.vertexHalfEdge = vertexHalfEdge;
        this.vertexSlots = vertexHalfEdge.length;
        this.vertexDeleted = new boolean[vertexSlots];
        this.faceHalfEdge = faceHalfEdge;
        this.faceSlots = faceHalfEdge.length;
        this.faceDeleted = new boolean[faceSlots];
        this.target = target;
        this.next = next;
        this.face = face;
        this.edgeSlots = target.length / 2;
        this.edgeDeleted = new boolean[edgeSlots];
    }

    /**
     * Builds the half-edge structure of a closed, consistently oriented 2-manifold.
     *
     * @throws NonManifoldMeshException naming the triangle, edge or vertex that is not manifold
     */
    public static HalfEdgeMesh of(TriangleMesh mesh) {
        return HalfEdgeBuilder.build(mesh);
    }

    // ---------------------------------------------------------------- navigation

    /** The twin of {@code h}: the same edge, the other way. */
    public static int twin(int h) {
        return h ^ 1;
    }

    /** The edge that owns half-edge {@code h}. */
    public static int edge(int h) {
        return h >> 1;
    }

    /** The vertex {@code h} points to. */
    public int target(int h) {
        return target[h];
    }

    /** The vertex {@code h} leaves from. */
    public int origin(int h) {
        return target[h ^ 1];
    }

    /** The next half-edge counter-clockwise in the triangle of {@code h}. */
    public int next(int h) {
        return next[h];
    }

    /** The previous half-edge in the triangle of {@code h} (two steps on, in a triangle). */
    public int prev(int h) {
        return next[next[h]];
    }

    /** The triangle {@code h} belongs to. */
    public int face(int h) {
        return face[h];
    }

    /** One half-edge leaving vertex {@code v}. */
    public int halfEdge(int v) {
        return vertexHalfEdge[v];
    }

    /** One half-edge of triangle {@code f}. */
    public int faceHalfEdge(int f) {
        return faceHalfEdge[f];
    }

    /**
     * The next half-edge leaving the same vertex as {@code h}, counter-clockwise seen from
     * outside: the twin of the half-edge that comes into the vertex in the triangle of {@code h}.
     */
    public int rotate(int h) {
        return next[next[h]] ^ 1;
    }

    /** The number of edges at vertex {@code v}. */
    public int valence(int v) {
        int h0 = vertexHalfEdge[v], h = h0, n = 0;
        do {
            n++;
            h = rotate(h);
        } while (h != h0);
        return n;
    }

    /** The half-edge from {@code a} to {@code b}, or -1 when they share no edge. */
    public int findHalfEdge(int a, int b) {
        int h0 = vertexHalfEdge[a], h = h0;
        do {
            if (target[h] == b) {
                return h;
            }
            h = rotate(h);
        } while (h != h0);
        return -1;
    }

    // ---------------------------------------------------------------- counts and slots

    /** Vertex handles run from 0 to this, deleted ones included. */
    public int vertexSlots() {
        return vertexSlots;
    }

    /** Triangle handles run from 0 to this, deleted ones included. */
    public int faceSlots() {
        return faceSlots;
    }

    /** Half-edge handles run from 0 to this, deleted ones included. */
    public int halfEdgeSlots() {
        return 2 * edgeSlots;
    }

    public int vertexCount() {
        return vertexSlots - deletedVertices;
    }

    public int faceCount() {
        return faceSlots - deletedFaces;
    }

    public int edgeCount() {
        return edgeSlots - deletedEdges;
    }

    public boolean isVertexDeleted(int v) {
        return vertexDeleted[v];
    }

    public boolean isFaceDeleted(int f) {
        return faceDeleted[f];
    }

    public boolean isHalfEdgeDeleted(int h) {
        return edgeDeleted[h >> 1];
    }

    /** V - E + F: 2 for a closed surface of genus 0. */
    public int eulerCharacteristic() {
        return vertexCount() - edgeCount() + faceCount();
    }

    // ---------------------------------------------------------------- geometry

    public double x(int v) {
        return position[3 * v];
    }

    public double y(int v) {
        return position[3 * v + 1];
    }

    public double z(int v) {
        return position[3 * v + 2];
    }

    public void setPosition(int v, double x, double y, double z) {
        position[3 * v] = x;
        position[3 * v + 1] = y;
        position[3 * v + 2] = z;
    }

    /**
     * The live position storage, three per vertex slot, for algorithms that read every vertex in
     * a hot loop. It is replaced (not updated) when a mutator grows the mesh or {@link #compact}
     * runs, so do not keep it across those.
     */
    public double[] positionArray() {
        return position;
    }

    /** A copy of the flat positions, three per vertex slot (deleted slots keep stale values). */
    public double[] copyPositions() {
        return Arrays.copyOf(position, 3 * vertexSlots);
    }

    /** Replaces every position with the first {@code 3 * vertexSlots()} values of {@code xyz}. */
    public void setPositions(double[] xyz) {
        if (xyz.length < 3 * vertexSlots) {
            throw new IllegalArgumentException("need " + 3 * vertexSlots + " coordinates, got " + xyz.length);
        }
        System.arraycopy(xyz, 0, position, 0, 3 * vertexSlots);
    }

    /**
     * Writes the unnormalised normal of triangle {@code f} (the cross product of two of its
     * edges: twice its area times its unit normal) into {@code out}, reading positions from
     * {@code xyz} (e.g. {@link #copyPositions}), so that algorithms can work on their own copy.
     */
    public void faceCross(int f, double[] xyz, double[] out) {
        int h = faceHalfEdge[f];
        int a = 3 * target[next[next[h]]], b = 3 * target[h], c = 3 * target[next[h]];
        double ux = xyz[b] - xyz[a], uy = xyz[b + 1] - xyz[a + 1], uz = xyz[b + 2] - xyz[a + 2];
        double vx = xyz[c] - xyz[a], vy = xyz[c + 1] - xyz[a + 1], vz = xyz[c + 2] - xyz[a + 2];
        out[0] = uy * vz - uz * vy;
        out[1] = uz * vx - ux * vz;
        out[2] = ux * vy - uy * vx;
    }

    /** {@link #faceCross} on the mesh's own positions. */
    public void faceCross(int f, double[] out) {
        faceCross(f, position, out);
    }

    // ---------------------------------------------------------------- mutators

    /**
     * Whether edge {@code h} can be flipped: the two vertices opposite it differ, are not yet
     * joined by an edge, and both ends of {@code h} keep at least three edges.
     */
    public boolean isFlipOk(int h) {
        if (edgeDeleted[h >> 1]) {
            return false;
        }
        int c = target[next[h]], d = target[next[h ^ 1]];
        if (c == d || findHalfEdge(c, d) >= 0) {
            return false;
        }
        return valence(origin(h)) > 3 && valence(target[h]) > 3;
    }

    /**
     * Replaces edge a-b of triangles (a, b, c) and (b, a, d) by edge d-c: the triangles become
     * (a, d, c) and (b, c, d). Afterwards {@code h} runs from d to c.
     *
     * @throws IllegalStateException when {@link #isFlipOk} does not hold
     */
    public void flip(int h) {
        if (!isFlipOk(h)) {
            throw new IllegalStateException("edge " + describe(h) + " cannot be flipped");
        }
        int t = h ^ 1;
        int h1 = next[h], h2 = next[h1], t1 = next[t], t2 = next[t1];
        int a = target[t], b = target[h], c = target[h1], d = target[t1];
        int f0 = face[h], f1 = face[t];

        target[h] = c;
        target[t] = d;
        link(t1, h, h2, f0);
        link(h1, t, t2, f1);
        vertexHalfEdge[a] = t1;
        vertexHalfEdge[b] = h1;
    }

    /**
     * Splits edge a-b of triangles (a, b, c) and (b, a, d) at a new vertex m at (x, y, z): four
     * triangles (a, m, c), (m, b, c), (m, a, d), (m, d, b) replace the two. Afterwards {@code h}
     * runs from a to m.
     *
     * @return the new vertex
     */
    public int split(int h, double x, double y, double z) {
        if (edgeDeleted[h >> 1]) {
            throw new IllegalStateException("half-edge " + h + " is deleted");
        }
        int t = h ^ 1;
        int h1 = next[h], h2 = next[h1], t1 = next[t], t2 = next[t1];
        int b = target[h];
        int f0 = face[h], f1 = face[t];

        int m = newVertex(x, y, z);
        int f2 = newFace(), f3 = newFace();
        int n0 = newEdge(), n1 = newEdge(), n2 = newEdge();

        target[h] = m;
        target[n0] = b;
        target[n0 ^ 1] = m;
        target[n1] = target[h1];
        target[n1 ^ 1] = m;
        target[n2] = target[t1];
        target[n2 ^ 1] = m;

        link(h, n1, h2, f0);
        link(n0, h1, n1 ^ 1, f2);
        link(t, t1, n2 ^ 1, f1);
        link(n2, t2, n0 ^ 1, f3);

        vertexHalfEdge[m] = n0;
        vertexHalfEdge[b] = h1;
        return m;
    }

    /**
     * Whether edge {@code h} (a to b) can be collapsed without leaving the mesh non-manifold:
     * the link condition (a and b share exactly the two neighbours opposite the edge) and more
     * than four vertices, so that a tetrahedron is never squashed flat.
     */
    public boolean isCollapseOk(int h) {
        if (edgeDeleted[h >> 1] || vertexCount() <= 4) {
            return false;
        }
        int a = origin(h), b = target[h];
        int c = target[next[h]], d = target[next[h ^ 1]];
        // A vertex opposite the edge with only three edges would be left with two: that only
        // happens when the edge belongs to a tetrahedron, which has nothing left to lose.
        if (c == d || valence(c) <= 3 || valence(d) <= 3) {
            return false;
        }
        int shared = 0;
        int g0 = vertexHalfEdge[a], g = g0;
        do {
            int w = target[g];
            if (w != b && findHalfEdge(b, w) >= 0) {
                if (w != c && w != d) {
                    return false;
                }
                shared++;
            }
            g = rotate(g);
        } while (g != g0);
        return shared == 2;
    }

    /**
     * Collapses edge {@code h}: its origin a merges into its target b, which keeps its position;
     * the two triangles on the edge disappear. Deletes one vertex, two triangles and three edges.
     *
     * @return b, the surviving vertex
     * @throws IllegalStateException when {@link #isCollapseOk} does not hold
     */
    public int collapse(int h) {
        if (!isCollapseOk(h)) {
            throw new IllegalStateException("edge " + describe(h) + " cannot be collapsed");
        }
        int t = h ^ 1;
        int h1 = next[h], h2 = next[h1], t1 = next[t], t2 = next[t1];
        int a = target[t], b = target[h], c = target[h1], d = target[t1];
        int f0 = face[h], f1 = face[t];
        int o2 = h2 ^ 1, p1 = t1 ^ 1;

        // Every half-edge that came into a now comes into b.
        int g0 = vertexHalfEdge[a], g = g0;
        do {
            target[g ^ 1] = b;
            g = rotate(g);
        } while (g != g0);

        // In triangle (a, b, c) the sides b-c and c-a become one edge. Twins are fixed pairs
        // (h ^ 1), so rather than re-pairing, h1 (b to c) takes the place of o2 (a to c, which
        // would now run b to c) in the triangle beyond; the pair (h2, o2) goes. Likewise in
        // (b, a, d), t2 (d to b) takes the place of p1 (d to a) and the pair (t1, p1) goes.
        replace(o2, h1);
        replace(p1, t2);

        vertexHalfEdge[b] = h1;
        if (vertexHalfEdge[c] == h2) {
            vertexHalfEdge[c] = h1 ^ 1;
        }
        if (vertexHalfEdge[d] == p1) {
            vertexHalfEdge[d] = t2;
        }

        deleteVertex(a);
        deleteFace(f0);
        deleteFace(f1);
        deleteEdge(h >> 1);
        deleteEdge(h2 >> 1);
        deleteEdge(t1 >> 1);
        return b;
    }

    /**
     * Drops the deleted slots, renumbering what is left in its old order (half-edge pairs stay
     * pairs).
     *
     * @return for each old vertex handle its new one, or -1 when it was deleted
     */
    public int[] compact() {
        int[] vmap = renumber(vertexDeleted, vertexSlots);
        int[] fmap = renumber(faceDeleted, faceSlots);
        int[] emap = renumber(edgeDeleted, edgeSlots);
        int nv = vertexCount(), nf = faceCount(), ne = edgeCount();

        double[] p = new double[3 * nv];
        int[] vh = new int[nv];
        for (int v = 0; v < vertexSlots; v++) {
            if (vmap[v] >= 0) {
                System.arraycopy(position, 3 * v, p, 3 * vmap[v], 3);
                vh[vmap[v]] = mapHalfEdge(emap, vertexHalfEdge[v]);
            }
        }
        int[] fh = new int[nf];
        for (int f = 0; f < faceSlots; f++) {
            if (fmap[f] >= 0) {
                fh[fmap[f]] = mapHalfEdge(emap, faceHalfEdge[f]);
            }
        }
        int[] tg = new int[2 * ne], nx = new int[2 * ne], fc = new int[2 * ne];
        for (int h = 0; h < 2 * edgeSlots; h++) {
            int m = mapHalfEdge(emap, h);
            if (m >= 0) {
                tg[m] = vmap[target[h]];
                nx[m] = mapHalfEdge(emap, next[h]);
                fc[m] = fmap[face[h]];
            }
        }
        position = p;
        vertexHalfEdge = vh;
        vertexSlots = nv;
        vertexDeleted = new boolean[nv];
        faceHalfEdge = fh;
        faceSlots = nf;
        faceDeleted = new boolean[nf];
        target = tg;
        next = nx;
        face = fc;
        edgeSlots = ne;
        edgeDeleted = new boolean[ne];
        deletedVertices = deletedFaces = deletedEdges = 0;
        return vmap;
    }

    /** The immutable indexed mesh of the live vertices and triangles, renumbered in order. */
    public TriangleMesh toTriangleMesh() {
        int[] vmap = renumber(vertexDeleted, vertexSlots);
        double[] p = new double[3 * vertexCount()];
        for (int v = 0; v < vertexSlots; v++) {
            if (vmap[v] >= 0) {
                System.arraycopy(position, 3 * v, p, 3 * vmap[v], 3);
            }
        }
        int[] tri = new int[3 * faceCount()];
        int k = 0;
        for (int f = 0; f < faceSlots; f++) {
            if (!faceDeleted[f]) {
                int h = faceHalfEdge[f];
                tri[k++] = vmap[target[next[next[h]]]];
                tri[k++] = vmap[target[h]];
                tri[k++] = vmap[target[next[h]]];
            }
        }
        return new TriangleMesh(p, tri);
    }

    // ---------------------------------------------------------------- validation

    /**
     * Checks every invariant of a closed manifold half-edge mesh: twins, next cycles of length
     * three, faces, origins, vertex fans (each vertex's outgoing half-edges form one cycle) and no
     * doubled edges.
     *
     * @throws IllegalStateException naming the first broken element
     */
    public void validate() {
        int[] outgoing = new int[vertexSlots];
        for (int h = 0; h < 2 * edgeSlots; h++) {
            if (edgeDeleted[h >> 1]) {
                continue;
            }
            int v = target[h];
            if (v < 0 || v >= vertexSlots || vertexDeleted[v]) {
                throw broken(h, "points to vertex " + v + ", which is not live");
            }
            if (v == target[h ^ 1]) {
                throw broken(h, "is a loop");
            }
            int n = next[h];
            if (n < 0 || n >= 2 * edgeSlots || edgeDeleted[n >> 1]) {
                throw broken(h, "has next " + n + ", which is not live");
            }
            if (next[next[n]] != h) {
                throw broken(h, "is not in a cycle of three half-edges");
            }
            int f = face[h];
            if (f < 0 || f >= faceSlots || faceDeleted[f]) {
                throw broken(h, "belongs to triangle " + f + ", which is not live");
            }
            if (face[n] != f) {
                throw broken(h, "and its next " + n + " belong to different triangles");
            }
            if (face[h ^ 1] == f) {
                throw broken(h, "and its twin belong to the same triangle");
            }
            if (target[next[next[h]]] != target[h ^ 1]) {
                throw broken(h, "leaves vertex " + target[h ^ 1] + " but its triangle comes in at "
                        + target[next[next[h]]]);
            }
            outgoing[target[h ^ 1]]++;
        }
        for (int f = 0; f < faceSlots; f++) {
            if (!faceDeleted[f]) {
                int h = faceHalfEdge[f];
                if (h < 0 || h >= 2 * edgeSlots || edgeDeleted[h >> 1] || face[h] != f) {
                    throw new IllegalStateException("triangle " + f + " names half-edge " + h + ", which is not its own");
                }
            }
        }
        int[] seen = new int[vertexSlots];
        Arrays.fill(seen, -1);
        for (int v = 0; v < vertexSlots; v++) {
            if (vertexDeleted[v]) {
                continue;
            }
            int h0 = vertexHalfEdge[v];
            if (h0 < 0 || h0 >= 2 * edgeSlots || edgeDeleted[h0 >> 1] || origin(h0) != v) {
                throw new IllegalStateException("vertex " + v + " names half-edge " + h0 + ", which does not leave it");
            }
            int h = h0, n = 0;
            do {
                if (seen[target[h]] == v) {
                    throw new IllegalStateException("vertex " + v + " has two edges to vertex " + target[h]);
                }
                seen[target[h]] = v;
                n++;
                h = rotate(h);
                if (n > outgoing[v]) {
                    break;
                }
            } while (h != h0);
            if (n != outgoing[v] || h != h0) {
                throw new IllegalStateException("vertex " + v + " is not manifold: its fan holds " + n + " of its "
                        + outgoing[v] + " edges");
            }
        }
    }

    /** "h (a -> b)", for messages. */
    public String describe(int h) {
        return h + " (vertex " + origin(h) + " -> " + target[h] + ")";
    }

    // ---------------------------------------------------------------- internals

    private IllegalStateException broken(int h, String what) {
        return new IllegalStateException("half-edge " + describe(h) + " " + what);
    }

    private void link(int h0, int h1, int h2, int f) {
        next[h0] = h1;
        next[h1] = h2;
        next[h2] = h0;
        face[h0] = face[h1] = face[h2] = f;
        faceHalfEdge[f] = h0;
    }

    /** Puts {@code by} where {@code old} stands in old's triangle. */
    private void replace(int old, int by) {
        int n = next[old], p = next[n], f = face[old];
        next[p] = by;
        next[by] = n;
        face[by] = f;
        faceHalfEdge[f] = by;
    }

    private int newVertex(double x, double y, double z) {
        if (vertexSlots == vertexHalfEdge.length) {
            int cap = Math.max(8, vertexSlots * 2);
            vertexHalfEdge = Arrays.copyOf(vertexHalfEdge, cap);
            vertexDeleted = Arrays.copyOf(vertexDeleted, cap);
        }
        if (position.length < 3 * (vertexSlots + 1)) {
            position = Arrays.copyOf(position, 3 * vertexHalfEdge.length);
        }
        int v = vertexSlots++;
        setPosition(v, x, y, z);
        return v;
    }

    private int newFace() {
        if (faceSlots == faceHalfEdge.length) {
            int cap = Math.max(8, faceSlots * 2);
            faceHalfEdge = Arrays.copyOf(faceHalfEdge, cap);
            faceDeleted = Arrays.copyOf(faceDeleted, cap);
        }
        return faceSlots++;
    }

    /** A new edge; returns its first half-edge (the second is its twin). */
    private int newEdge() {
        if (2 * edgeSlots == target.length) {
            int cap = Math.max(16, target.length * 2);
            target = Arrays.copyOf(target, cap);
            next = Arrays.copyOf(next, cap);
            face = Arrays.copyOf(face, cap);
            edgeDeleted = Arrays.copyOf(edgeDeleted, cap / 2);
        }
        return 2 * edgeSlots++;
    }

    private void deleteVertex(int v) {
        vertexDeleted[v] = true;
        deletedVertices++;
    }

    private void deleteFace(int f) {
        faceDeleted[f] = true;
        deletedFaces++;
    }

    private void deleteEdge(int e) {
        edgeDeleted[e] = true;
        deletedEdges++;
    }

    private static int[] renumber(boolean[] deleted, int slots) {
        int[] map = new int[slots];
        int k = 0;
        for (int i = 0; i < slots; i++) {
            map[i] = deleted[i] ? -1 : k++;
        }
        return map;
    }

    private static int mapHalfEdge(int[] edgeMap, int h) {
        int e = edgeMap[h >> 1];
        return e < 0 ? -1 : 2 * e + (h & 1);
    }
}
