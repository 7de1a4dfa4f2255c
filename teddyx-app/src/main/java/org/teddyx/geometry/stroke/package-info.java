/**
 * The stroke stage (thesis Section II): recording a press / drag / release, filtering points to a
 * minimum spacing, repairing pen artefacts (seam overshoot, tiny corner loops), validating that
 * the loop bounds a simple polygon (O(n log n) sweep), the thesis's determinant orientation, and
 * the stroke files (the app's JSON and poly2tri's .dat).
 */
package org.teddyx.geometry.stroke;
