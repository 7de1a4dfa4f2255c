/** The built-in strokes (the teddy bear the window opens on, the thesis's samples) and generated ones for benchmarks. */
package org.teddyx.samples;
