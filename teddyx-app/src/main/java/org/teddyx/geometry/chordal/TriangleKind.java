package org.teddyx.geometry.chordal;

/**
 * Thesis Section II: "terminal triangles, which have two external edges, sleeve triangles which
 * have only one external edge, and junction triangles that have no external edges". An external
 * edge is a polygon (stroke) edge. A polygon that is a single triangle has three.
 */
public enum TriangleKind {
    /** Two external edges: the end of a limb. */
    TERMINAL,
    /** One external edge: part of a limb. */
    SLEEVE,
    /** No external edge: where limbs meet. */
    JUNCTION,
    /** Three external edges: the whole polygon is this one triangle. */
    SOLE;

    /** The kinds of the triangles of a triangulation, by its neighbour array (-1 across an external edge). */
    static TriangleKind[] classify(int[] neighbors) {
        TriangleKind[] kinds = new TriangleKind[neighbors.length / 3];
        for (int t = 0; t < kinds.length; t++) {
            int external = 0;
            for (int i = 0; i < 3; i++) {
                if (neighbors[3 * t + i] < 0) {
                    external++;
                }
            }
            kinds[t] = switch (external) {
                case 0 -> JUNCTION;
                case 1 -> SLEEVE;
                case 2 -> TERMINAL;
                default -> SOLE;
            };
        }
        return kinds;
    }
}
