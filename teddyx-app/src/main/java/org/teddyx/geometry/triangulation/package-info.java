/**
 * The triangulation stage (thesis Section II): the thesis's convex split with a true-diagonal
 * check added, divide-and-conquer Delaunay (Guibas-Stolfi) in each convex piece, the joined
 * approximate CDT, and Lawson flips to the exact constrained Delaunay triangulation.
 */
package org.teddyx.geometry.triangulation;
