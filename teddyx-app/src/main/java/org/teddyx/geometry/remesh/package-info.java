/**
 * The beautification after the thesis's route: isotropic remeshing onto the inflated surface (the
 * silhouette kept on the stroke) and volume-keeping fairing; and the same remeshing confined to
 * a band round a seam of an edited figure, as wide as its crease needs ({@code SeamRemesher},
 * {@code SeamReach}: a cut's rim, an extruded part's joint), projected
 * onto a thin-plate blend of its two sides ({@code ThinPlateFairing}).
 */
package org.teddyx.geometry.remesh;
