package org.teddyx.sculpt;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * What changed on a {@link Sculpture}'s surface since a consumer last looked: the vertices that
 * moved, appeared or whose triangles changed, and the triangles that appeared, vanished or
 * changed corners. Each consumer (the graphic buffers, the haptic model) has its own, taken from
 * {@link Sculpture#watch}, and drains it at its own pace; a consumer that falls behind sees the
 * union of the steps it missed.
 *
 * <p>Used on the thread that edits the sculpture.
 */
public final class SurfaceChanges {
    private final SlotSet vertices = new SlotSet();
    private final SlotSet faces = new SlotSet();
    private boolean everything = true;

    SurfaceChanges() {}

    void vertex(int v) {
        if (!everything) {
            vertices.add(v);
        }
    }

    void face(int f) {
        if (!everything) {
            faces.add(f);
        }
    }

    void all() {
        everything = true;
        vertices.clear();
        faces.clear();
    }

    /** Whether anything changed. */
    public boolean isEmpty() {
        return !everything && vertices.size() == 0 && faces.size() == 0;
    }

    /** Whether the consumer must take the whole surface again (a new figure, or its first look). */
    public boolean everything() {
        return everything;
    }

    /**
     * The triangle slots whose corners or corner positions changed, appeared or vanished, plus,
     * with {@code normalRing}, those whose corner normals changed (the triangles around the
     * neighbours of moved vertices, since a vertex normal averages the triangles around it).
     * Slots may be deleted or beyond {@link HalfEdgeMesh#faceSlots} (an undone stroke's); the
     * consumer clears those. Meaningless when {@link #everything}.
     */
    public int[] dirtyFaces(HalfEdgeMesh mesh, boolean normalRing) {
        SlotSet out = new SlotSet();
        for (int i = 0; i < faces.size(); i++) {
            out.add(faces.get(i));
        }
        SlotSet ring = normalRing ? new SlotSet() : null;
        for (int i = 0; i < vertices.size(); i++) {
            int v = vertices.get(i);
            if (isLive(mesh, v)) {
                int h0 = mesh.halfEdge(v), h = h0;
                do {
                    out.add(mesh.face(h));
                    if (ring != null) {
                        ring.add(mesh.target(h));
                    }
                    h = mesh.rotate(h);
                } while (h != h0);
            }
        }
        if (ring != null) {
            for (int i = 0; i < ring.size(); i++) {
                int v = ring.get(i);
                int h0 = mesh.halfEdge(v), h = h0;
                do {
                    out.add(mesh.face(h));
                    h = mesh.rotate(h);
                } while (h != h0);
            }
        }
        return out.toArray();
    }

    /** Forgets what was seen: the consumer is up to date. */
    public void clear() {
        everything = false;
        vertices.clear();
        faces.clear();
    }

    static boolean isLive(HalfEdgeMesh mesh, int v) {
        return v < mesh.vertexSlots() && !mesh.isVertexDeleted(v);
    }
}
