/**
 * Parts that join (Monster Mash, Dvorožňák et al. 2020; Teddy's successors): a new closed stroke
 * inflated into a part, placed in depth against a figure (in front, behind, through, or at a given
 * z), and merged with it into one closed manifold surface with a smooth blend at the seam.
 * {@code Joining} is the entry point; the merge is a smooth union of the two parts' signed distance
 * fields ({@code SignedDistanceGrid}, {@code SmoothUnion}) extracted by {@code MarchingTetrahedra}.
 * See docs/joining.md.
 */
package org.teddyx.geometry.joining;
