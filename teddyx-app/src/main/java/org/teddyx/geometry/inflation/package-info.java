/**
 * Thesis Section II, polygonal mesh construction: the flat figure (pruned and fanned
 * triangulation, y up) lifted by each chordal point's elevation, sleeve edges turned into arcs of
 * the given roundness, mirrored into a closed mesh.
 */
package org.teddyx.geometry.inflation;
