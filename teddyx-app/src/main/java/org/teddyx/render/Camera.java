package org.teddyx.render;

import org.teddyx.mesh.Vec3;

/**
 * Column-major 4x4 matrices for the mesh view, computed in Java so that the same numbers drive
 * OpenGL ({@code glLoadMatrixd}) and any software check of what OpenGL drew.
 */
public final class Camera {
    private Camera() {}

    /** A perspective projection, as {@code gluPerspective}. */
    public static double[] perspective(double fovyDegrees, double aspect, double near, double far) {
        double f = 1 / Math.tan(Math.toRadians(fovyDegrees) / 2);
        double[] m = new double[16];
        m[0] = f / aspect;
        m[5] = f;
        m[10] = (far + near) / (near - far);
        m[11] = -1;
        m[14] = 2 * far * near / (near - far);
        return m;
    }

    /**
     * An orthographic projection, as {@code glOrtho(-halfHeight*aspect, halfHeight*aspect,
     * -halfHeight, halfHeight, near, far)}: every pixel looks along the same direction, so a
     * stroke drawn over the view stands for a straight fence through the figure.
     */
    public static double[] orthographic(double halfHeight, double aspect, double near, double far) {
        double[] m = new double[16];
        m[0] = 1 / (halfHeight * aspect);
        m[5] = 1 / halfHeight;
        m[10] = -2 / (far - near);
        m[14] = -(far + near) / (far - near);
        m[15] = 1;
        return m;
    }

    /**
     * The half height, at the figure's centre, that the perspective view of {@code bounds} at
     * {@code zoom} shows: the orthographic view with it shows the figure's middle at the same size.
     */
    public static double halfHeightAtCentre(double[] bounds, double zoom, double fovyDegrees) {
        double half = Math.toRadians(fovyDegrees) / 2;
        double distance = boundingRadius(bounds) / Math.sin(half) / zoom;
        return distance * Math.tan(half);
    }

    /**
     * The model-view matrix that centres {@code bounds} (min xyz, max xyz), applies the viewer's
     * rotation (a column-major 3x3) and steps back so that the bounding sphere fills the view at
     * {@code zoom} 1 for the vertical field of view {@code fovyDegrees}.
     */
    public static double[] fitModelView(double[] bounds, double[] rotation3, double zoom, double fovyDegrees) {
        double cx = (bounds[0] + bounds[3]) / 2, cy = (bounds[1] + bounds[4]) / 2, cz = (bounds[2] + bounds[5]) / 2;
        double radius = boundingRadius(bounds);
        double distance = radius / Math.sin(Math.toRadians(fovyDegrees) / 2) / zoom;
        double[] m = new double[16];
        for (int col = 0; col < 3; col++) {
            for (int row = 0; row < 3; row++) {
                m[4 * col + row] = rotation3[3 * col + row];
            }
        }
        // translation = R * (-c) then back along -z by the distance
        m[12] = -(m[0] * cx + m[4] * cy + m[8] * cz);
        m[13] = -(m[1] * cx + m[5] * cy + m[9] * cz);
        m[14] = -(m[2] * cx + m[6] * cy + m[10] * cz) - distance;
        m[15] = 1;
        return m;
    }

    /** Near and far planes that enclose the bounding sphere at the fitted distance. */
    public static double[] nearFar(double[] bounds, double zoom, double fovyDegrees) {
        double radius = boundingRadius(bounds);
        double distance = radius / Math.sin(Math.toRadians(fovyDegrees) / 2) / zoom;
        return new double[] {Math.max(distance - 2 * radius, distance * 1e-3), distance + 2 * radius};
    }

    public static double boundingRadius(double[] bounds) {
        double dx = bounds[3] - bounds[0], dy = bounds[4] - bounds[1], dz = bounds[5] - bounds[2];
        double r = Vec3.length(dx, dy, dz) / 2;
        return r > 0 ? r : 1;
    }

    /** The identity rotation (column-major 3x3). */
    public static double[] identityRotation() {
        return new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1};
    }

    /**
     * Projects a point through model-view and projection to window coordinates (origin bottom
     * left, as {@code glReadPixels} returns rows) for a {@code width} x {@code height} viewport.
     * Writes x, y, and the clip-space w into {@code out}.
     */
    public static void project(double[] modelView, double[] projection, double x, double y, double z,
                               int width, int height, double[] out) {
        double ex = modelView[0] * x + modelView[4] * y + modelView[8] * z + modelView[12];
        double ey = modelView[1] * x + modelView[5] * y + modelView[9] * z + modelView[13];
        double ez = modelView[2] * x + modelView[6] * y + modelView[10] * z + modelView[14];
        double ew = modelView[3] * x + modelView[7] * y + modelView[11] * z + modelView[15];
        double cx = projection[0] * ex + projection[4] * ey + projection[8] * ez + projection[12] * ew;
        double cy = projection[1] * ex + projection[5] * ey + projection[9] * ez + projection[13] * ew;
        double cw = projection[3] * ex + projection[7] * ey + projection[11] * ez + projection[15] * ew;
        out[0] = (cx / cw + 1) / 2 * width;
        out[1] = (cy / cw + 1) / 2 * height;
        out[2] = cw;
    }
}
