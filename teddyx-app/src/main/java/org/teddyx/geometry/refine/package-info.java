/**
 * Thesis Section III, refinement: each vertex moved towards a quadric surface fitted to its
 * neighbours in a local normal frame, sharp edges kept.
 */
package org.teddyx.geometry.refine;
