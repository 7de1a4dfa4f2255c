package org.teddyx.geometry.joining;

/**
 * The regular grid the fields are sampled on: {@code nx * ny * nz} points {@code h} apart from
 * the corner {@code (x0, y0, z0)}, numbered x fastest.
 */
record SampleGrid(double x0, double y0, double z0, double h, int nx, int ny, int nz) {
    /** The grid over {@code box} (min x, y, z, max x, y, z) grown by {@code margin} on every side. */
    static SampleGrid covering(double[] box, double margin, double h) {
        int nx = (int) Math.ceil((box[3] - box[0] + 2 * margin) / h) + 1;
        int ny = (int) Math.ceil((box[4] - box[1] + 2 * margin) / h) + 1;
        int nz = (int) Math.ceil((box[5] - box[2] + 2 * margin) / h) + 1;
        return new SampleGrid(box[0] - margin, box[1] - margin, box[2] - margin, h, nx, ny, nz);
    }

    int points() {
        return nx * ny * nz;
    }

    int index(int i, int j, int k) {
        return (k * ny + j) * nx + i;
    }

    double x(int i) {
        return x0 + i * h;
    }

    double y(int j) {
        return y0 + j * h;
    }

    double z(int k) {
        return z0 + k * h;
    }

    /** The first index whose coordinate is at least {@code v}, clamped to [0, n - 1]. */
    static int ceil(double v, double origin, double h, int n) {
        return Math.max(0, Math.min(n - 1, (int) Math.ceil((v - origin) / h)));
    }

    /** The last index whose coordinate is at most {@code v}, clamped to [0, n - 1]. */
    static int floor(double v, double origin, double h, int n) {
        return Math.max(0, Math.min(n - 1, (int) Math.floor((v - origin) / h)));
    }
}
