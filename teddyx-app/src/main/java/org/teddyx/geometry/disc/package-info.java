/**
 * The disc inflation: Teddy's round profile taken from the stroke itself, each point raised by
 * the largest disc inside the stroke that touches it nearest the point (the medial radius the
 * chordal axis approximates), so that a circle gives a sphere and a sleeve a round tube; in the
 * thesis's elevation mode lowered to the thesis's measure at the chordal axis.
 */
package org.teddyx.geometry.disc;
