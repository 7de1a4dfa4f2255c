package org.teddyx.haptics;

import org.teddyx.falcon.DeviceCapabilities;

/**
 * Where the mesh sits in the device's workspace: the viewer's rotation, a uniform scale and the
 * mesh point at the workspace centre. Immutable; the user interface publishes a new one whenever
 * the figure is rotated and the servo thread reads it once per tick.
 *
 * <p>A device point {@code d} (metres) is the mesh point {@code p = centre + R^T d / scale}, where
 * {@code R} is the viewer's rotation (the same column-major 3x3 as {@code Camera}) and
 * {@code scale} is metres per mesh unit. The thesis rotates the ODE trimesh each tick; moving the
 * tool sphere into the mesh's frame instead is the same geometry (a sphere has no orientation),
 * and it keeps GIMPACT from re-transforming every vertex whenever the figure turns.
 */
public final class ViewTransform {
    private final double r00, r01, r02, r10, r11, r12, r20, r21, r22;
    private final double scale;
    private final double cx, cy, cz;

    /**
     * @param rotation3 the viewer's rotation, column-major 3x3 (orthonormal)
     * @param scale device metres per mesh unit
     * @param centre the mesh point that sits at the workspace centre
     */
    public ViewTransform(double[] rotation3, double scale, double[] centre) {
        if (rotation3.length != 9 || centre.length != 3) {
            throw new IllegalArgumentException("rotation must have 9 entries and centre 3");
        }
        if (!(scale > 0) || Double.isInfinite(scale)) {
            throw new IllegalArgumentException("scale must be finite and > 0, got " + scale);
        }
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                double dot = 0;
                for (int k = 0; k < 3; k++) {
                    dot += rotation3[3 * i + k] * rotation3[3 * j + k];
                }
                if (!(Math.abs(dot - (i == j ? 1 : 0)) <= 1e-6)) {
                    throw new IllegalArgumentException("rotation columns " + i + " and " + j + " are not orthonormal");
                }
            }
        }
        // Row-major copy of R: r<row><col>, from the column-major input.
        r00 = rotation3[0]; r10 = rotation3[1]; r20 = rotation3[2];
        r01 = rotation3[3]; r11 = rotation3[4]; r21 = rotation3[5];
        r02 = rotation3[6]; r12 = rotation3[7]; r22 = rotation3[8];
        this.scale = scale;
        cx = centre[0];
        cy = centre[1];
        cz = centre[2];
    }

    /** The mesh unscaled and unrotated, its origin at the workspace centre. */
    public static ViewTransform identity() {
        return new ViewTransform(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 1, new double[3]);
    }

    /**
     * Fits a mesh's bounding sphere ({@code bounds}: min xyz, max xyz) into the sphere inscribed
     * in the workspace, shrunk by {@code margin} (0.8 leaves room around the figure to approach it).
     */
    public static ViewTransform fit(double[] bounds, DeviceCapabilities device, double[] rotation3, double margin) {
        double dx = bounds[3] - bounds[0], dy = bounds[4] - bounds[1], dz = bounds[5] - bounds[2];
        double radius = Math.sqrt(dx * dx + dy * dy + dz * dz) / 2;
        double scale = radius > 0 ? margin * device.workspaceHalfWidth() / radius : 1;
        double[] centre = {(bounds[0] + bounds[3]) / 2, (bounds[1] + bounds[4]) / 2, (bounds[2] + bounds[5]) / 2};
        return new ViewTransform(rotation3, scale, centre);
    }

    /** Metres per mesh unit. */
    public double scale() {
        return scale;
    }

    /** Writes the mesh point of device point (x, y, z) into {@code out}. */
    public void toMesh(double x, double y, double z, double[] out) {
        double s = 1 / scale;
        double mx = (r00 * x + r10 * y + r20 * z) * s + cx;
        double my = (r01 * x + r11 * y + r21 * z) * s + cy;
        double mz = (r02 * x + r12 * y + r22 * z) * s + cz;
        out[0] = mx;
        out[1] = my;
        out[2] = mz;
    }

    /** Writes the device point of mesh point (x, y, z) into {@code out}. */
    public void toDevice(double x, double y, double z, double[] out) {
        double px = (x - cx) * scale, py = (y - cy) * scale, pz = (z - cz) * scale;
        out[0] = r00 * px + r01 * py + r02 * pz;
        out[1] = r10 * px + r11 * py + r12 * pz;
        out[2] = r20 * px + r21 * py + r22 * pz;
    }

    /**
     * Writes the device-frame vector of mesh-frame vector (x, y, z) into {@code out}, lengths
     * scaled to metres: a mesh-frame penetration becomes a device-frame spring extension.
     */
    public void vectorToDevice(double x, double y, double z, double[] out) {
        double ox = r00 * x + r01 * y + r02 * z, oy = r10 * x + r11 * y + r12 * z, oz = r20 * x + r21 * y + r22 * z;
        out[0] = ox * scale;
        out[1] = oy * scale;
        out[2] = oz * scale;
    }
}
