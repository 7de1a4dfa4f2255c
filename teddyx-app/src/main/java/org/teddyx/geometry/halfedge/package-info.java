/**
 * The half-edge mesh the refinement, the remeshing and the sculpting edit: manifold-checked
 * split, collapse and flip, and a journal of edits for undo and for keeping other models in step.
 */
package org.teddyx.geometry.halfedge;
