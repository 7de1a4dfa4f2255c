package org.teddyx.geometry.inflation;

/**
 * Keeps the flat triangulation valid when the smoothing moves chordal points within the plane.
 * The thesis smooths all three coordinates; on a sharply bent sleeve, pulling a chordal point
 * towards its neighbours can turn a thin flat triangle over, and a flat triangle turned over
 * would make the upper surface fold through itself. Each chordal point with such a triangle
 * around it goes back to where it was in the plane (keeping its smoothed height), until no
 * triangle is turned over. This ends: every point goes back at most once, and with all of them
 * back the triangulation is the valid one it started as.
 */
final class FoldGuard {
    private FoldGuard() {}

    /**
     * @param figure the flat figure (its points are the original positions)
     * @param moved the proposed x, y, z of every point
     * @return how many chordal points were put back in the plane ({@code moved} is updated)
     */
    static int unfold(PlanarFigure figure, double[] moved) {
        double[] original = figure.xy();
        double[] xy = new double[original.length];
        for (int p = 0; p < figure.pointCount(); p++) {
            xy[2 * p] = moved[3 * p];
            xy[2 * p + 1] = moved[3 * p + 1];
        }
        boolean[] reverted = new boolean[figure.pointCount()];
        int count = 0;
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int t = 0; t < figure.triangleCount(); t++) {
                int a = figure.corner(t, 0), b = figure.corner(t, 1), c = figure.corner(t, 2);
                if (PlanarFigureCheck.orientation(xy, a, b, c) > 0) {
                    continue;
                }
                for (int p : new int[] {a, b, c}) {
                    if (figure.isChordal(p) && !reverted[p]) {
                        reverted[p] = true;
                        count++;
                        xy[2 * p] = moved[3 * p] = original[2 * p];
                        xy[2 * p + 1] = moved[3 * p + 1] = original[2 * p + 1];
                        changed = true;
                    }
                }
            }
        }
        return count;
    }
}
