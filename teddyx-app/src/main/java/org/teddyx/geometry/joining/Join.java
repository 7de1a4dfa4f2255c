package org.teddyx.geometry.joining;

import org.teddyx.mesh.TriangleMesh;

/**
 * A figure and a new part merged into one.
 *
 * @param mesh the closed, manifold union with its blended seam
 * @param offset the z offset the part was moved by to its depth
 * @param spacing the sampling grid's step
 * @param gridPoints how many points the grid has
 * @param extractedTriangles how many triangles the extraction made before the remeshing
 */
public record Join(TriangleMesh mesh, double offset, double spacing, int gridPoints, int extractedTriangles) {}
