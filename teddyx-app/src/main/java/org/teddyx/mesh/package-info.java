/**
 * Triangle meshes as flat arrays, the measures of a figure's quality (smallest angle, dihedral
 * angle, edge-length spread, volume, closedness), and shapes to test with.
 */
package org.teddyx.mesh;
