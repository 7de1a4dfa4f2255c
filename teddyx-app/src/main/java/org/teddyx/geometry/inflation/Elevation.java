package org.teddyx.geometry.inflation;

/**
 * The height of each chordal point above the drawing plane (thesis Section II): the elevation
 * factor times the point's distance measure of {@link ElevationMode}. Boundary points stay at 0.
 */
public final class Elevation {
    private Elevation() {}

    /**
     * Heights for every point of {@code figure}: 0 for boundary points, positive for chordal ones.
     * A chordal point with no boundary neighbour (possible only in {@link ElevationMode#TEDDY})
     * falls back to the thesis measure, the only distance it has.
     */
    public static double[] heights(PlanarFigure figure, ElevationMode mode, double factor) {
        if (!(factor > 0) || !Double.isFinite(factor)) {
            throw new IllegalArgumentException("elevation factor must be positive and finite, got " + factor);
        }
        int n = figure.pointCount();
        double[] allSum = new double[n];
        int[] allCount = new int[n];
        double[] boundarySum = new double[n];
        int[] boundaryCount = new int[n];
        EdgeTable edges = EdgeTable.of(figure.triangles());
        for (int e = 0; e < edges.size(); e++) {
            int a = edges.low(e), b = edges.high(e);
            double length = Math.hypot(figure.x(a) - figure.x(b), figure.y(a) - figure.y(b));
            allSum[a] += length;
            allSum[b] += length;
            allCount[a]++;
            allCount[b]++;
            if (!figure.isChordal(b)) {
                boundarySum[a] += length;
                boundaryCount[a]++;
            }
            if (!figure.isChordal(a)) {
                boundarySum[b] += length;
                boundaryCount[b]++;
            }
        }
        double[] h = new double[n];
        for (int p = 0; p < n; p++) {
            if (!figure.isChordal(p)) {
                continue;
            }
            boolean teddy = mode == ElevationMode.TEDDY && boundaryCount[p] > 0;
            double measure = teddy ? boundarySum[p] / boundaryCount[p] : allSum[p] / allCount[p];
            h[p] = factor * measure;
        }
        return h;
    }
}
