package org.teddyx.testing;

import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.Camera;
import org.teddyx.render.CursorSnapshot;

/** Haptic cursors placed relative to a figure, so a test reads the same whatever the figure's units. */
public final class Cursors {
    private Cursors() {}

    /**
     * A cursor at the figure's bounding-box centre plus ({@code ux}, {@code uy}, {@code uz}) bounding
     * radii, {@code ur} bounding radii in size, with force ({@code fx}, {@code fy}, {@code fz}) N.
     */
    public static CursorSnapshot near(TriangleMesh figure, double ux, double uy, double uz, double ur,
                                  double fx, double fy, double fz, double maxForce, boolean touching) {
        double[] b = figure.bounds();
        double r = Camera.boundingRadius(b);
        return new CursorSnapshot((b[0] + b[3]) / 2 + ux * r, (b[1] + b[4]) / 2 + uy * r, (b[2] + b[5]) / 2 + uz * r, ur * r,
                fx, fy, fz, maxForce, touching);
    }
}
