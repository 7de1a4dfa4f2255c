package org.teddyx.geometry.chordal;

/** An edge of the chordal axis tree, between two of its points (indices into the owner's points). */
public record AxisEdge(int from, int to) { }
