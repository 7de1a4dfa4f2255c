package org.teddyx.haptics;

import org.teddyx.mesh.Vec3;

/**
 * The thesis's spring-damper contact (Section V calls the project's models "simple spring damper
 * models"): a spring along the penetration and damping of the velocity along it only, so sliding
 * is not slowed. The damping force is bounded by the spring force, as in Hunt and Crossley's
 * contact model where damping grows with the penetration: the force starts from zero at first
 * touch instead of with a velocity kick, and a quickly withdrawn cursor is never pulled into the
 * surface. The result is clamped to the device's maximum force.
 */
final class SpringDamper {
    private SpringDamper() {}

    /**
     * Writes the force into {@code out}.
     *
     * @param ex the spring's extension, device frame, m (zero out of contact)
     * @param vx the device's velocity, m/s
     */
    static void force(double ex, double ey, double ez, double vx, double vy, double vz,
            double stiffness, double damping, double maxForce, double[] out) {
        double len = Vec3.length(ex, ey, ez);
        if (len == 0) {
            out[0] = out[1] = out[2] = 0;
            return;
        }
        double nx = ex / len, ny = ey / len, nz = ez / len;
        double spring = stiffness * len;
        double damper = Math.max(-spring, Math.min(spring, damping * Vec3.dot(vx, vy, vz, nx, ny, nz)));
        double f = Math.min(spring - damper, maxForce);
        out[0] = f * nx;
        out[1] = f * ny;
        out[2] = f * nz;
    }
}
