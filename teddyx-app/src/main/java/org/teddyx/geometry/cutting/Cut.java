package org.teddyx.geometry.cutting;

import org.teddyx.mesh.TriangleMesh;

/**
 * The figure after a cut: the part kept, closed by its cut faces.
 *
 * @param mesh the closed figure
 * @param faces how many cut faces close it (one per rim loop: a stroke across two arms gives two)
 * @param faceTriangles how many of its triangles make the cut faces
 * @param rounded whether the rim was rounded: a rounding asked for is left out, the rim sharp, where
 *     the rounded blend would cross the figure (two pieces of the part kept close together, the
 *     blends of their rims meeting)
 */
public record Cut(TriangleMesh mesh, int faces, int faceTriangles, boolean rounded) {}
