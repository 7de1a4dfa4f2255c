/**
 * Sculpting with the haptic tool, carving and extruding as the thesis does: sphere stamps that carve and extrude with a
 * falloff, dynamic topology that keeps the edges even, undo and redo, and the worker thread that
 * keeps the graphic and haptic models in step without ever making the servo thread wait.
 */
package org.teddyx.sculpt;
