package org.teddyx.geometry.extrusion;

import org.teddyx.mesh.TriangleMesh;

/**
 * The figure after an extrusion: the surface inside the base loop replaced by the swept part.
 *
 * @param mesh the closed figure
 * @param rimVertices how many vertices the hole's rim has, where the new part is stitched on
 * @param newVertices how many vertices the new part adds (numbered last)
 * @param newTriangles how many triangles make the new part (numbered last)
 * @param reach how far the new part's apex lies from the base's centre, the silhouette's reach
 */
public record Extruded(TriangleMesh mesh, int rimVertices, int newVertices, int newTriangles, double reach) {}
