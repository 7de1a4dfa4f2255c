package org.teddyx.geometry.remesh;

/**
 * The edge length a figure asks for at a point, where its shape knows better than one length
 * for the whole figure: a thin limb or a tip bends round in a few of the uniform edges, so the
 * angle between their faces is large however well shaped they are, unless the edges there are
 * shorter in proportion to the radius it bends with.
 */
@FunctionalInterface
public interface SizeField {
    /** The length wanted at (x, y, z), positive; the remesher never goes above its uniform length. */
    double at(double x, double y, double z);
}
