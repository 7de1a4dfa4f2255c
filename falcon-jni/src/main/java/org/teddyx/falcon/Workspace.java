package org.teddyx.falcon;

/** A device's workspace: the box its end effector can reach, in metres, in the HDAL frame. */
public record Workspace(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) {
    /** From HDAL's order: minx, miny, minz, maxx, maxy, maxz. */
    public static Workspace of(double[] hdal) {
        return new Workspace(hdal[0], hdal[1], hdal[2], hdal[3], hdal[4], hdal[5]);
    }

    /** Whether a point lies in the box, faces included. */
    public boolean contains(double x, double y, double z) {
        return x >= minX && x <= maxX && y >= minY && y <= maxY && z >= minZ && z <= maxZ;
    }

    /** HDAL's order: minx, miny, minz, maxx, maxy, maxz. */
    public double[] toArray() {
        return new double[] {minX, minY, minZ, maxX, maxY, maxZ};
    }

    /** The box's centre into {@code out[0..2]}. */
    public void centre(double[] out) {
        out[0] = (minX + maxX) / 2;
        out[1] = (minY + maxY) / 2;
        out[2] = (minZ + maxZ) / 2;
    }

    /** Half the shortest edge: the radius of the largest ball the box holds. */
    public double halfWidth() {
        return Math.min(maxX - minX, Math.min(maxY - minY, maxZ - minZ)) / 2;
    }

    /**
     * The 4x4 column-major transform that maps this workspace onto {@code app}: each axis scaled
     * and translated so that the boxes coincide, or, with {@code uniformScale}, scaled by the
     * smallest of the three ratios with the centres matched, so that shapes keep their
     * proportions. HDAL's {@code hdluGenerateHapticToAppWorkspaceTransform}, in pure Java.
     */
    public void transformTo(Workspace app, boolean uniformScale, double[] transform) {
        double[] haptic = toArray(), target = app.toArray();
        double[] scale = new double[3];
        for (int i = 0; i < 3; i++) {
            double extent = haptic[i + 3] - haptic[i];
            if (!(extent > 0)) {
                throw new IllegalArgumentException("haptic workspace axis " + i + " is empty: [" + haptic[i] + ", "
                        + haptic[i + 3] + "]");
            }
            scale[i] = (target[i + 3] - target[i]) / extent;
        }
        if (uniformScale) {
            double s = Math.min(scale[0], Math.min(scale[1], scale[2]));
            scale[0] = scale[1] = scale[2] = s;
        }
        java.util.Arrays.fill(transform, 0, 16, 0.0);
        for (int i = 0; i < 3; i++) {
            double hapticCentre = (haptic[i] + haptic[i + 3]) / 2;
            double appCentre = (target[i] + target[i + 3]) / 2;
            transform[i * 5] = scale[i];
            transform[12 + i] = appCentre - scale[i] * hapticCentre;
        }
        transform[15] = 1;
    }
}
