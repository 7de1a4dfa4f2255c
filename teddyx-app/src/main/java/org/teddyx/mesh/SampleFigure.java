package org.teddyx.mesh;

/** The figure a first-time user sees when TeddyX opens with nothing given. */
public final class SampleFigure {
    private SampleFigure() {}

    /** The built-in sample mesh. */
    public static TriangleMesh mesh() {
        return Icosphere.create(3, 1.0);
    }
}
