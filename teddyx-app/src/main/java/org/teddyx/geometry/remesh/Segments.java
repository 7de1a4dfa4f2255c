package org.teddyx.geometry.remesh;

/** The nearest point of a segment to a point. */
final class Segments {
    private Segments() {}

    /**
     * Writes the point of the segment from {@code p[a..a + 3)} to {@code p[b..b + 3)} nearest to
     * {@code x} into {@code out} and returns its squared distance.
     */
    static double closest(double[] p, int a, int b, double[] x, double[] out) {
        double dx = p[b] - p[a], dy = p[b + 1] - p[a + 1], dz = p[b + 2] - p[a + 2];
        double len = dx * dx + dy * dy + dz * dz;
        double s = len > 0 ? ((x[0] - p[a]) * dx + (x[1] - p[a + 1]) * dy + (x[2] - p[a + 2]) * dz) / len : 0;
        s = Math.max(0, Math.min(1, s));
        out[0] = p[a] + s * dx;
        out[1] = p[a + 1] + s * dy;
        out[2] = p[a + 2] + s * dz;
        double ex = out[0] - x[0], ey = out[1] - x[1], ez = out[2] - x[2];
        return ex * ex + ey * ey + ez * ez;
    }
}
