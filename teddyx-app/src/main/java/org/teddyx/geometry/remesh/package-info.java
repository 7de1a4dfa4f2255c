/**
 * The beautification after the thesis's route: isotropic remeshing onto the inflated surface (the
 * silhouette kept on the stroke) and volume-keeping fairing.
 */
package org.teddyx.geometry.remesh;
