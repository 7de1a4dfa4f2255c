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
}
