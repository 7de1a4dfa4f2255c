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
}
