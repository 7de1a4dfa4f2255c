package org.teddyx.render;

import org.teddyx.mesh.TriangleMesh;

/**
 * The viewer's own frame (eye space: x to the right of the view, y up, the eye looking down -z)
 * for an operation drawn over the view. Teddy's cutting and smoothing take a stroke in a figure's
 * x-y plane, the figure seen along its z axis; a figure moved into this frame is seen exactly so
 * when the view is orthographic, so a stroke drawn over the view cuts or smooths where it was
 * drawn. The model-view matrix is a rotation and a translation, so the move keeps every shape,
 * volume and orientation, and {@link #fromView} undoes it to the rounding of one rotation.
 */
public final class ViewFrame {
    private final double[] modelView;
    private final double[] inverse;
    private final CameraMatrices camera;

    private ViewFrame(CameraMatrices camera) {
        this.camera = camera;
        this.modelView = camera.modelView();
        this.inverse = CameraMatrices.invert(modelView);
    }

    /**
     * The frame of the view that drew with {@code camera}.
     *
     * @throws IllegalArgumentException when the view is not orthographic (a stroke over a
     * perspective view would stand for a fan of lines of sight, not a fence along one direction)
     */
    public static ViewFrame of(CameraMatrices camera) {
        if (!camera.orthographic()) {
            throw new IllegalArgumentException("an operation over the view needs an orthographic view");
        }
        return new ViewFrame(camera);
    }

    /** {@code figure} moved into the view's frame; its triangles and colours as they were. */
    public TriangleMesh toView(TriangleMesh figure) {
        return figure.withPositions(transform(modelView, figure.positions()));
    }

    /** {@code figure}, given in the view's frame, moved back into the figure's own frame. */
    public TriangleMesh fromView(TriangleMesh figure) {
        return figure.withPositions(transform(inverse, figure.positions()));
    }

    /**
     * Pane pixels (origin top left, as a mouse event gives them) of a {@code width} x
     * {@code height} pane as points of the view's x-y plane: {x..., y...}.
     */
    public double[][] strokeInView(double[] px, double[] py, int width, int height) {
        double[] x = new double[px.length], y = new double[px.length];
        for (int i = 0; i < px.length; i++) {
            double[] ray = camera.ray(px[i] + 0.5, height - py[i] - 0.5, width, height);
            // The line of sight's start, in eye space: every point along it has the same x and y.
            x[i] = modelView[0] * ray[0] + modelView[4] * ray[1] + modelView[8] * ray[2] + modelView[12];
            y[i] = modelView[1] * ray[0] + modelView[5] * ray[1] + modelView[9] * ray[2] + modelView[13];
        }
        return new double[][] {x, y};
    }

    /** A point (x, y, z) of the figure's own frame in the view's frame. */
    public double[] pointToView(double x, double y, double z) {
        return transform(modelView, new double[] {x, y, z});
    }

    /** A point (x, y, z) of the view's frame in the figure's own frame. */
    public double[] pointFromView(double x, double y, double z) {
        return transform(inverse, new double[] {x, y, z});
    }

    /** A direction of the figure's own frame in the view's frame (turned, not moved). */
    public double[] directionToView(double x, double y, double z) {
        return new double[] {modelView[0] * x + modelView[4] * y + modelView[8] * z, modelView[1] * x + modelView[5] * y + modelView[9] * z,
            modelView[2] * x + modelView[6] * y + modelView[10] * z};
    }

    /** How many pane pixels of a pane {@code height} pixels high one unit of the view's x-y plane spans. */
    public double pixelsPerUnit(int height) {
        return camera.projection()[5] * height / 2;
    }

    private static double[] transform(double[] m, double[] p) {
        double[] out = new double[p.length];
        for (int i = 0; i < p.length; i += 3) {
            double x = p[i], y = p[i + 1], z = p[i + 2];
            out[i] = m[0] * x + m[4] * y + m[8] * z + m[12];
            out[i + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
            out[i + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
        }
        return out;
    }
}
