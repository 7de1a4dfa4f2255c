/**
 * {@code ./teddyx COMMAND}: the window, the pipeline's commands (triangulate, inflate, refine,
 * humps, figures), the haptic ones (feel, devices, falcon), the JNI example and the benchmarks,
 * with one-line errors and exit status 2 for bad input.
 */
package org.teddyx.cli;
