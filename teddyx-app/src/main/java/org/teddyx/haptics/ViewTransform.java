package org.teddyx.haptics;

import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.falcon.Workspace;
import org.teddyx.mesh.Vec3;

/**
 * The workspace-to-scene mapping: where the mesh sits in the device's workspace. A device point
 * {@code d} (metres, device frame: x right, y up, z toward the user) first goes through the HDAL's
 * haptic-to-application workspace transform, a uniform scale and a translation
 * ({@code v = s d + t}, as {@code hdluGenerateHapticToAppWorkspaceTransform} makes it), into the
 * scene as the viewer shows it; the viewer's rotation {@code R} (column-major 3x3, as
 * {@code Camera}), which turns the figure about its centre {@code c}, is then undone:
 * {@code p = c + R^T (v - c)}. So the cursor stays where the device holds it on screen whichever
 * way the user turns the figure, and the device's axes stay the screen's.
 *
 * <p>Immutable; the user interface publishes a new one whenever the figure is turned or replaced,
 * and the servo thread reads it once per tick. The thesis rotates the ODE trimesh each tick;
 * moving the tool sphere into the mesh's frame instead is the same geometry (a sphere has no
 * orientation), and it keeps GIMPACT from re-transforming every vertex whenever the figure turns.
 */
public final class ViewTransform {
    private final double r00, r01, r02, r10, r11, r12, r20, r21, r22;
    /** Mesh units per metre, and the translation of the workspace transform. */
    private final double s, tx, ty, tz;
    private final double cx, cy, cz;

    /**
     * @param rotation3 the viewer's rotation, column-major 3x3 (orthonormal)
     * @param scale device metres per mesh unit
     * @param centre the mesh point that sits at the device frame's origin, and the rotation's centre
     */
    public ViewTransform(double[] rotation3, double scale, double[] centre) {
        this(rotation3, uniform(1 / requirePositive(scale), centre), centre);
    }

    /**
     * @param rotation3 the viewer's rotation, column-major 3x3 (orthonormal)
     * @param workspaceTransform the haptic-to-scene workspace transform, column-major 4x4: a uniform
     *     scale and a translation (the form {@code hdluGenerateHapticToAppWorkspaceTransform} gives
     *     with {@code uniformScale}; a sphere must stay a sphere)
     * @param centre the mesh point the viewer turns the figure about
     */
    public ViewTransform(double[] rotation3, double[] workspaceTransform, double[] centre) {
        if (rotation3.length != 9 || workspaceTransform.length != 16 || centre.length != 3) {
            throw new IllegalArgumentException("rotation must have 9 entries, the workspace transform 16 and centre 3");
        }
        double[] m = workspaceTransform;
        requirePositive(m[0]);
        for (int col = 0; col < 4; col++) {
            for (int row = 0; row < 4; row++) {
                double expected = col == 3 ? (row == 3 ? 1 : m[12 + row]) : (row == col ? m[0] : 0);
                if (m[4 * col + row] != expected || !Double.isFinite(m[4 * col + row])) {
                    throw new IllegalArgumentException("the workspace transform must be a uniform scale and a translation;"
                            + " entry (" + row + ", " + col + ") is " + m[4 * col + row]);
                }
            }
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
        s = m[0];
        tx = m[12];
        ty = m[13];
        tz = m[14];
        cx = centre[0];
        cy = centre[1];
        cz = centre[2];
    }

    private static double requirePositive(double scale) {
        if (!(scale > 0) || Double.isInfinite(scale)) {
            throw new IllegalArgumentException("scale must be finite and > 0, got " + scale);
        }
        return scale;
    }

    private static double[] uniform(double scale, double[] translation) {
        double[] m = new double[16];
        m[0] = m[5] = m[10] = scale;
        m[12] = translation[0];
        m[13] = translation[1];
        m[14] = translation[2];
        m[15] = 1;
        return m;
    }

    /** The mesh unscaled and unrotated, its origin at the workspace centre. */
    public static ViewTransform identity() {
        return new ViewTransform(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 1, new double[3]);
    }

    /**
     * Fits a mesh's bounding sphere ({@code bounds}: min xyz, max xyz) into the ball inscribed in
     * the device's workspace, shrunk by {@code margin} (0.8 leaves room around the figure to
     * approach it): the HDAL's workspace transform, uniform, from the device's box onto the cube
     * of half-edge {@code radius / margin} about the figure's centre.
     */
    public static ViewTransform fit(double[] bounds, DeviceCapabilities device, double[] rotation3, double margin) {
        double dx = bounds[3] - bounds[0], dy = bounds[4] - bounds[1], dz = bounds[5] - bounds[2];
        double radius = Vec3.length(dx, dy, dz) / 2;
        double[] c = {(bounds[0] + bounds[3]) / 2, (bounds[1] + bounds[4]) / 2, (bounds[2] + bounds[5]) / 2};
        Workspace haptic = device.workspace();
        double half = radius > 0 ? radius / margin : haptic.halfWidth();
        Workspace scene = new Workspace(c[0] - half, c[1] - half, c[2] - half, c[0] + half, c[1] + half, c[2] + half);
        double[] transform = new double[16];
        haptic.transformTo(scene, true, transform);
        return new ViewTransform(rotation3, transform, c);
    }

    /** This mapping with the viewer's rotation replaced: the figure turned, the workspace unmoved. */
    public ViewTransform rotated(double[] rotation3) {
        return new ViewTransform(rotation3, uniform(s, new double[] {tx, ty, tz}), new double[] {cx, cy, cz});
    }

    /** Metres per mesh unit. */
    public double scale() {
        return 1 / s;
    }

    /** Writes the mesh point of device point (x, y, z) into {@code out}. */
    public void toMesh(double x, double y, double z, double[] out) {
        double vx = s * x + tx - cx, vy = s * y + ty - cy, vz = s * z + tz - cz;
        double mx = r00 * vx + r10 * vy + r20 * vz + cx;
        double my = r01 * vx + r11 * vy + r21 * vz + cy;
        double mz = r02 * vx + r12 * vy + r22 * vz + cz;
        out[0] = mx;
        out[1] = my;
        out[2] = mz;
    }

    /** Writes the device point of mesh point (x, y, z) into {@code out}. */
    public void toDevice(double x, double y, double z, double[] out) {
        double px = x - cx, py = y - cy, pz = z - cz;
        double vx = r00 * px + r01 * py + r02 * pz + cx;
        double vy = r10 * px + r11 * py + r12 * pz + cy;
        double vz = r20 * px + r21 * py + r22 * pz + cz;
        out[0] = (vx - tx) / s;
        out[1] = (vy - ty) / s;
        out[2] = (vz - tz) / s;
    }

    /**
     * Writes the device-frame vector of mesh-frame vector (x, y, z) into {@code out}, lengths
     * scaled to metres: a mesh-frame penetration becomes a device-frame spring extension.
     */
    public void vectorToDevice(double x, double y, double z, double[] out) {
        double ox = Vec3.dot(r00, r01, r02, x, y, z), oy = Vec3.dot(r10, r11, r12, x, y, z), oz = Vec3.dot(r20, r21, r22, x, y, z);
        out[0] = ox / s;
        out[1] = oy / s;
        out[2] = oz / s;
    }

    /** Writes the mesh-frame direction of device-frame direction (x, y, z) into {@code out}: turned, not scaled (a force). */
    public void directionToMesh(double x, double y, double z, double[] out) {
        double mx = Vec3.dot(r00, r10, r20, x, y, z), my = Vec3.dot(r01, r11, r21, x, y, z), mz = Vec3.dot(r02, r12, r22, x, y, z);
        out[0] = mx;
        out[1] = my;
        out[2] = mz;
    }
}
