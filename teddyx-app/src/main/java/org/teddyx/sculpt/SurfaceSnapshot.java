package org.teddyx.sculpt;

import org.teddyx.mesh.TriangleMesh;

/**
 * The sculpted figure at one moment, for consumers that keep per-triangle state across edits
 * (the haptic model's chunks): the figure, and for each triangle slot of the sculpture (a handle
 * that stays put while the surface is edited) its index in {@code mesh}, or -1 where the slot
 * holds no triangle.
 */
public record SurfaceSnapshot(TriangleMesh mesh, int[] triangleOfFace) { }
