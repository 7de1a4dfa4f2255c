package org.teddyx.render;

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
        double[] nf = Camera.nearFar(bounds, pose.zoom(), MeshRenderer.FOVY_DEGREES);
        double[] projection = Camera.perspective(MeshRenderer.FOVY_DEGREES, (double) width / Math.max(1, height), nf[0], nf[1]);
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

    /** Window coordinates (origin bottom left) and clip w of a model-space point; see {@link Camera#project}. */
    public void project(double x, double y, double z, int width, int height, double[] out) {
        Camera.project(modelView, projection, x, y, z, width, height, out);
    }
}
