/**
 * Teddy's extrusion (Igarashi et al. 1999, Section 4.3 and 5.3): a closed base loop drawn on the
 * surface and a silhouette stroke pull a new part out of the figure. {@code Extrusion} is the
 * entry point, {@code BaseLoop} the loop in the x-y plane, {@code BaseHole} the surface opened
 * inside it, {@code SilhouetteAxis} the silhouette's skeleton and widths, {@code SweptPart} the
 * base ring swept along it to a rounded cap, {@code PartLast} the figure numbered with the part
 * last after the joint is remeshed onto a blend ({@code remesh.SeamRemesher});
 * {@code Digging} the same strokes swept into the figure, Teddy's digging.
 */
package org.teddyx.geometry.extrusion;
