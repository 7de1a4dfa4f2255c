package org.teddyx.geometry.joining;

import org.teddyx.mesh.TriangleMesh;

/**
 * The z offset that puts a new part at the depth asked for against a figure, both seen along
 * their z axis. Where their shadows on the x-y plane overlap, columns on a lattice sample the
 * figure's and the part's front (highest) and back (lowest) crossings: in front, the part's back
 * surface is lifted just clear of the figure's front over all of the overlap and then sunk into
 * it by {@link #SINK} of the part's thickness, so the two always overlap in depth (at the column
 * that set the lift the part's back lies below the figure's front and above its back, or beyond
 * it into the figure); behind is the mirror image; through centres the part's middle on the
 * figure's mean middle over the overlap.
 */
final class PartPlacement {
    /** How far, as a share of the part's thickness, it sinks into the figure in front or behind. */
    static final double SINK = 0.25;
    /** Columns along each side of the overlap's box. */
    static final int LATTICE = 64;

    private PartPlacement() {}

    /**
     * The z offset for {@code part} at {@code depth} against {@code figure}.
     *
     * @throws InvalidJoinException when their shadows on the x-y plane do not overlap
     */
    static double offset(TriangleMesh figure, TriangleMesh part, JoinDepth depth) {
        if (depth.mode() == JoinDepth.Mode.OFFSET) {
            return depth.offset();
        }
        double[] fb = figure.bounds(), pb = part.bounds();
        double x0 = Math.max(fb[0], pb[0]), x1 = Math.min(fb[3], pb[3]), y0 = Math.max(fb[1], pb[1]), y1 = Math.min(fb[4], pb[4]);
        ColumnCrossings fc = ColumnCrossings.of(figure), pc = ColumnCrossings.of(part);
        double thickness = pb[5] - pb[2];
        double lift = Double.NEGATIVE_INFINITY, drop = Double.POSITIVE_INFINITY, middle = 0;
        int columns = 0;
        if (x0 < x1 && y0 < y1) {
            for (int j = 0; j < LATTICE; j++) {
                double y = y0 + (j + 0.5) * (y1 - y0) / LATTICE;
                for (int i = 0; i < LATTICE; i++) {
                    double x = x0 + (i + 0.5) * (x1 - x0) / LATTICE;
                    double[] a = fc.at(x, y), b = pc.at(x, y);
                    if (a.length < 2 || b.length < 2) {
                        continue;
                    }
                    double aBack = a[0], aFront = a[a.length - 1], bBack = b[0], bFront = b[b.length - 1];
                    lift = Math.max(lift, aFront - bBack);
                    drop = Math.min(drop, aBack - bFront);
                    middle += (aBack + aFront) / 2 - (bBack + bFront) / 2;
                    columns++;
                }
            }
        }
        if (columns == 0) {
            throw new InvalidJoinException(String.format(java.util.Locale.ROOT,
                    "the new part (x %.4g..%.4g, y %.4g..%.4g) does not overlap the figure (x %.4g..%.4g, y %.4g..%.4g) seen along z;"
                    + " draw the stroke over the figure", pb[0], pb[3], pb[1], pb[4], fb[0], fb[3], fb[1], fb[4]));
        }
        return switch (depth.mode()) {
            case FRONT -> lift - SINK * thickness;
            case BACK -> drop + SINK * thickness;
            case THROUGH -> middle / columns;
            case OFFSET -> depth.offset();
        };
    }
}
