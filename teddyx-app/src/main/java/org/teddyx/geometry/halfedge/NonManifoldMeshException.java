package org.teddyx.geometry.halfedge;

/**
 * Indexed triangles that do not form a closed, consistently oriented 2-manifold, so no
 * half-edge structure exists for them. The message names the offending triangle, edge (its two
 * vertex indices) or vertex, 0-based as in the {@code TriangleMesh} it was built from.
 */
public final class NonManifoldMeshException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public NonManifoldMeshException(String message) {
        super(message);
    }
}
