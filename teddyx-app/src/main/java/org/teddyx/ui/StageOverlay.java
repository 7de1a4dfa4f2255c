package org.teddyx.ui;

/**
 * One stage of the 2D pipeline drawn over the stroke on the sketchpad, in the pad's coordinates:
 * line segments ({@code x0 y0 x1 y1} each) and filled triangles ({@code x0 y0 x1 y1 x2 y2} each).
 */
public record StageOverlay(Stage stage, double[] segments, double[] triangles) {
    /** The 2D stages the thesis illustrates (Section III), in pipeline order. */
    public enum Stage {
        POLYGON("Polygon"),
        CONVEX_SPLITS("Convex splits"),
        CDT("Constrained Delaunay triangulation"),
        CHORDAL_AXIS("Chordal axis"),
        PRUNED_TRIANGULATION("Pruned triangulation");

        private final String title;

        Stage(String title) {
            this.title = title;
        }

        public String title() {
            return title;
        }
    }

    public StageOverlay {
        if (stage == null) {
            throw new IllegalArgumentException("overlay needs a stage");
        }
        if (segments.length % 4 != 0) {
            throw new IllegalArgumentException(stage + ": segments need 4 numbers each, got " + segments.length);
        }
        if (triangles.length % 6 != 0) {
            throw new IllegalArgumentException(stage + ": triangles need 6 numbers each, got " + triangles.length);
        }
        segments = segments.clone();
        triangles = triangles.clone();
    }

    /** An overlay of segments only. */
    public static StageOverlay ofSegments(Stage stage, double[] segments) {
        return new StageOverlay(stage, segments, new double[0]);
    }

    /** An overlay of triangles, drawn filled and outlined. */
    public static StageOverlay ofTriangles(Stage stage, double[] triangles) {
        return new StageOverlay(stage, new double[0], triangles);
    }

    @Override
    public double[] segments() {
        return segments.clone();
    }

    @Override
    public double[] triangles() {
        return triangles.clone();
    }

    public int segmentCount() {
        return segments.length / 4;
    }

    public int triangleCount() {
        return triangles.length / 6;
    }
}
