/**
 * The 2D pipeline of the thesis's Section II, stage by stage: {@code predicates} (robust
 * orientation and in-circle tests), {@code stroke} (the drawn loop: filtering, validation, repair,
 * orientation, files), {@code triangulation} (convex split, divide-and-conquer Delaunay, the
 * joined approximate CDT and Lawson flips to the exact CDT) and {@code chordal} (terminal, sleeve
 * and junction triangles, the chordal axis, pruning and fanning, the final triangulation).
 */
package org.teddyx.geometry;
