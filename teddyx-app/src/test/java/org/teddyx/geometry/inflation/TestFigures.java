package org.teddyx.geometry.inflation;

/** Hand-made flat figures for benchmarks outside this package. */
public final class TestFigures {
    private TestFigures() {}

    /** A straight capped sleeve with about {@code boundaryPoints} boundary points, as a stroke of that many would give. */
    public static PlanarFigure sleeveOfAbout(int boundaryPoints) {
        int cells = Math.max(1, (boundaryPoints - 10) / 2);
        return FigureBuilder.straightSleeve(cells * 0.05, 1, cells, 4);
    }

    /** Three sleeves around a junction triangle. */
    public static PlanarFigure threeArms() {
        return FigureBuilder.threeArms(1, 0.25, new int[] {8, 5, 3}, 4);
    }
}
