package org.teddyx.feel;

import org.teddyx.haptics.ViewTransform;
import org.teddyx.mesh.Vec3;
import org.teddyx.render.CameraMatrices;

/**
 * Where the plain mouse puts the haptic cursor: the device point at depth {@code deviceZ} that the
 * viewer draws under the pointer. The device's x and y axes are the screen's, so a pointer pixel
 * and a depth fix the point: unproject the pixel onto the eye-space plane that the device depth
 * maps to, and take that eye point back through the model-view and the workspace-to-scene mapping.
 */
public final class MousePointer {
    private MousePointer() {}

    /**
     * Writes into {@code out} the device point (m) drawn at pane pixel ({@code px}, {@code py})
     * (origin top left, as Swing reports it) of a {@code width} x {@code height} view, at device
     * depth {@code deviceZ}.
     */
    public static void devicePoint(double px, double py, int width, int height, CameraMatrices camera, ViewTransform view,
                                   double deviceZ, double[] out) {
        double[] mv = camera.modelView(), proj = camera.projection();
        double[] p = new double[3];
        view.toMesh(0, 0, deviceZ, p);
        // Eye-space depth of the device's plane z = deviceZ: the device's axes are the eye's, so it is one plane.
        double ez = mv[2] * p[0] + mv[6] * p[1] + mv[10] * p[2] + mv[14];
        double ndcX = 2 * px / width - 1, ndcY = 1 - 2 * py / height;
        double ex = (ndcX * -ez - proj[8] * ez) / proj[0];
        double ey = (ndcY * -ez - proj[9] * ez) / proj[5];
        // The model-view is a rotation and a translation: its inverse is R^T (e - t).
        double qx = ex - mv[12], qy = ey - mv[13], qz = ez - mv[14];
        double mx = Vec3.dot(mv[0], mv[1], mv[2], qx, qy, qz);
        double my = Vec3.dot(mv[4], mv[5], mv[6], qx, qy, qz);
        double mz = Vec3.dot(mv[8], mv[9], mv[10], qx, qy, qz);
        view.toDevice(mx, my, mz, out);
        out[2] = deviceZ;
    }
}
