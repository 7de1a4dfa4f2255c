/**
 * Teddy's cutting (Igarashi et al. 1999, Section 4.3): a stroke drawn across the figure, seen
 * along its z axis, cuts off the part on one side; the cut face is closed with an even
 * triangulation of the rim loop laid out on the cutting surface. {@code Cutting} is the entry
 * point, {@code CuttingFence} the stroke as a surface, {@code CutFace} the closing of the rim; the
 * rim is then remeshed onto a rounded blend ({@code remesh.SeamRemesher}).
 */
package org.teddyx.geometry.cutting;
