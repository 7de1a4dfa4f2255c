/**
 * Thesis Sections II and III, smoothing: the chordal axis between junctions fitted with uniform cubic
 * B-splines, and the hump roughness that measures what the fitting removes.
 */
package org.teddyx.geometry.smoothing;
