/**
 * The second inflation, beside the thesis's chordal-axis one: the stroke's interior meshed evenly,
 * the Poisson equation -Lap f = 4 solved on it with f = 0 on the stroke, and the height sqrt(f)
 * raised above and mirrored below (the idea of Ink-and-Ray and Monster Mash). A circle gives a
 * sphere, since f = R^2 - r^2 there.
 */
package org.teddyx.geometry.poisson;
