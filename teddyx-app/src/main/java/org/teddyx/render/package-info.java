/**
 * The mesh viewing pane's OpenGL (JOGL): vertex and normal buffers drawn with glDrawArrays, the
 * camera and arcball, the haptic cursor, and offscreen rendering for pictures and benchmarks.
 */
package org.teddyx.render;
