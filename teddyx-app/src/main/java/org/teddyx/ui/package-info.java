/**
 * The Swing window of the thesis's appendix: the sketchpad with the overlays of every 2D stage,
 * the mesh viewing pane, the figure's parameters, the device controls, and figure builds off the
 * Event Dispatch Thread.
 */
package org.teddyx.ui;
