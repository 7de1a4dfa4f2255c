/**
 * The thesis's illustrations redrawn from the code ({@code ./teddyx figures}): every 2D stage and
 * the inflation's construction, elevation and smoothing, on the faithful route (REPRODUCING.md).
 */
package org.teddyx.figures;
