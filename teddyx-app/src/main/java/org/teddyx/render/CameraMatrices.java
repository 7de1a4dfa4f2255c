package org.teddyx.render;

import org.teddyx.mesh.Vec3;

/**
 * The projection and model-view matrices (column-major 4x4) of one frame, as loaded into OpenGL,
 * so a test or a picking step can project points exactly as OpenGL did.
 */
public record CameraMatrices(double[] projection, double[] modelView) {
    public CameraMatrices {
        projection = projection.clone();
        modelView = modelView.clone();
    }

    /** The matrices that fit {@code bounds} into a {@code width} x {@code height} view under {@code pose}. */
    public static CameraMatrices fit(double[] bounds, ViewPose pose, int width, int height) {
        return fit(bounds, pose, width, height, false);
    }

    /**
     * The same, seen in perspective or, when {@code orthographic}, along parallel lines of sight
     * at the size the perspective view gives the figure's centre.
     */
    public static CameraMatrices fit(double[] bounds, ViewPose pose, int width, int height, boolean orthographic) {
        double[] nf = Camera.nearFar(bounds, pose.zoom(), MeshRenderer.FOVY_DEGREES);
        double aspect = (double) width / Math.max(1, height);
        double[] projection = orthographic
                ? Camera.orthographic(Camera.halfHeightAtCentre(bounds, pose.zoom(), MeshRenderer.FOVY_DEGREES), aspect, nf[0], nf[1])
                : Camera.perspective(MeshRenderer.FOVY_DEGREES, aspect, nf[0], nf[1]);
        double[] modelView = Camera.fitModelView(bounds, pose.rotation3(), pose.zoom(), MeshRenderer.FOVY_DEGREES);
        return new CameraMatrices(projection, modelView);
    }

    @Override
    public double[] projection() {
        return projection.clone();
    }

    @Override
    public double[] modelView() {
        return modelView.clone();
    }

    /** Whether the lines of sight are parallel (an orthographic projection). */
    public boolean orthographic() {
        return projection[15] == 1 && projection[11] == 0;
    }

    /** Window coordinates (origin bottom left) and clip w of a model-space point; see {@link Camera#project}. */
    public void project(double x, double y, double z, int width, int height, double[] out) {
        Camera.project(modelView, projection, x, y, z, width, height, out);
    }

    /**
     * The ray in model space through window point (wx, wy) (origin bottom left): the point on
     * the near plane and the unit direction towards the far plane, {x, y, z, dx, dy, dz}. The
     * inverse of {@link #project}, for picking what the pointer is over.
     */
    public double[] ray(double wx, double wy, int width, int height) {
        double[] inverse = invert(multiply(projection, modelView));
        double nx = 2 * wx / width - 1, ny = 2 * wy / height - 1;
        double[] near = unproject(inverse, nx, ny, -1), far = unproject(inverse, nx, ny, 1);
        double dx = far[0] - near[0], dy = far[1] - near[1], dz = far[2] - near[2];
        double len = Vec3.length(dx, dy, dz);
        return new double[] {near[0], near[1], near[2], dx / len, dy / len, dz / len};
    }

    private static double[] unproject(double[] inverse, double x, double y, double z) {
        double[] out = new double[3];
        double w = inverse[3] * x + inverse[7] * y + inverse[11] * z + inverse[15];
        for (int r = 0; r < 3; r++) {
            out[r] = (inverse[r] * x + inverse[4 + r] * y + inverse[8 + r] * z + inverse[12 + r]) / w;
        }
        return out;
    }

    /** a b, column-major 4x4. */
    private static double[] multiply(double[] a, double[] b) {
        double[] c = new double[16];
        for (int col = 0; col < 4; col++) {
            for (int row = 0; row < 4; row++) {
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    sum += a[4 * k + row] * b[4 * col + k];
                }
                c[4 * col + row] = sum;
            }
        }
        return c;
    }

    /** The inverse of a column-major 4x4 by Gauss-Jordan elimination with partial pivoting. */
    static double[] invert(double[] m) {
        double[][] a = new double[4][8];
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                a[r][c] = m[4 * c + r];
            }
            a[r][4 + r] = 1;
        }
        for (int c = 0; c < 4; c++) {
            int pivot = c;
            for (int r = c + 1; r < 4; r++) {
                if (Math.abs(a[r][c]) > Math.abs(a[pivot][c])) {
                    pivot = r;
                }
            }
            double[] t = a[c];
            a[c] = a[pivot];
            a[pivot] = t;
            double p = a[c][c];
            if (p == 0) {
                throw new IllegalStateException("the camera matrix is singular");
            }
            for (int k = 0; k < 8; k++) {
                a[c][k] /= p;
            }
            for (int r = 0; r < 4; r++) {
                if (r != c && a[r][c] != 0) {
                    double f = a[r][c];
                    for (int k = 0; k < 8; k++) {
                        a[r][k] -= f * a[c][k];
                    }
                }
            }
        }
        double[] out = new double[16];
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                out[4 * c + r] = a[r][4 + c];
            }
        }
        return out;
    }
}
