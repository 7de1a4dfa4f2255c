package org.teddyx.sculpt;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * The part of the surface a tool sphere works on: the vertices inside the sphere that are
 * connected, through edges inside it, to the vertex nearest its centre. Taking the connected
 * piece rather than every vertex in the ball keeps a tool that reaches through a thin part of the
 * figure from also moving the far side.
 *
 * <p>A reusable workspace for one thread.
 */
final class ToolRegion {
    private final SlotSet members = new SlotSet();
    private int[] queue = new int[256];

    /**
     * Gathers the region of the sphere at (x, y, z) with radius {@code reach}; afterwards
     * {@link #size} and {@link #vertex} list it, nearest vertex first. Empty when no vertex lies
     * inside the sphere.
     */
    void gather(HalfEdgeMesh mesh, double x, double y, double z, double reach) {
        members.clear();
        double[] p = mesh.positionArray();
        double r2 = reach * reach, best = r2;
        int seed = -1;
        // Brute force: one pass over the positions costs tens of microseconds at 100k triangles,
        // less than keeping a spatial index up to date under every split and collapse.
        for (int v = 0, n = mesh.vertexSlots(); v < n; v++) {
            double dx = p[3 * v] - x, dy = p[3 * v + 1] - y, dz = p[3 * v + 2] - z;
            double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < best && !mesh.isVertexDeleted(v)) {
                best = d2;
                seed = v;
            }
        }
        if (seed < 0) {
            return;
        }
        members.add(seed);
        int head = 0, tail = 0;
        queue[tail++] = seed;
        while (head < tail) {
            int v = queue[head++];
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                int w = mesh.target(h);
                if (!members.contains(w) && distance2(p, w, x, y, z) < r2) {
                    members.add(w);
                    if (tail == queue.length) {
                        queue = java.util.Arrays.copyOf(queue, 2 * tail);
                    }
                    queue[tail++] = w;
                }
                h = mesh.rotate(h);
            } while (h != h0);
        }
    }

    int size() {
        return members.size();
    }

    int vertex(int i) {
        return members.get(i);
    }

    boolean contains(int v) {
        return members.contains(v);
    }

    int[] toArray() {
        return members.toArray();
    }

    static double distance2(double[] p, int v, double x, double y, double z) {
        double dx = p[3 * v] - x, dy = p[3 * v + 1] - y, dz = p[3 * v + 2] - z;
        return dx * dx + dy * dy + dz * dz;
    }
}
