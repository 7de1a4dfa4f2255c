package org.teddyx.haptics;

/**
 * The thesis's spring-damper contact (Section V calls the project's models "simple spring damper
 * models"): a spring along the penetration, damping of the velocity along it only (sliding is not
 * slowed), never pulling the cursor into the surface when it leaves quickly, and clamped to the
 * device's maximum force.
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
        double len = Math.sqrt(ex * ex + ey * ey + ez * ez);
        if (len == 0) {
            out[0] = out[1] = out[2] = 0;
            return;
        }
        double nx = ex / len, ny = ey / len, nz = ez / len;
        double along = stiffness * len - damping * (vx * nx + vy * ny + vz * nz);
        double f = Math.min(Math.max(along, 0), maxForce);
        out[0] = f * nx;
        out[1] = f * ny;
        out[2] = f * nz;
    }
}
