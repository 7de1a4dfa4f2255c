/**
 * The chordal stage (thesis Section II): terminal, sleeve and junction triangles, the initial
 * chordal axis, its pruning with terminal fans and the junction case, and the final
 * triangulation split along the pruned axis that the 3D step inflates
 * ({@link org.teddyx.geometry.chordal.ChordalTriangulation}).
 */
package org.teddyx.geometry.chordal;
