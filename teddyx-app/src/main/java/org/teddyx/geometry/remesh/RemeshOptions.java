package org.teddyx.geometry.remesh;

/**
 * How the figure is remeshed.
 *
 * @param edgeLength the target edge length; 0 derives it from the figure ({@link IsotropicRemesher#targetEdgeLength})
 * @param iterations rounds of split, collapse, flip, relax and project (Botsch and Kobbelt use 5-10)
 * @param fairingSteps rounds of volume-keeping Taubin smoothing after the last round
 * @param triangles with a derived length, the triangles the curvature-adaptive sizing
 *     ({@link CurvatureSizing}) aims at; 0 for one derived length over the whole figure
 */
public record RemeshOptions(double edgeLength, int iterations, int fairingSteps, int triangles) {
    /**
     * One length derived from the figure, 8 rounds, 10 fairing steps (enough to smooth the
     * inflation's ribs away, see docs/inflation.md). The curvature-adaptive sizing
     * ({@link #withAdaptiveTriangles}, with {@link #ADAPTIVE_TRIANGLES}) meets the dihedral bounds
     * on far more pen blobs, but one of the seeded notched crowns of the fold tests crosses itself
     * with it, so it is not yet the default.
     */
    public static final RemeshOptions DEFAULT = new RemeshOptions(0, 8, 10, 0);

    /** The adaptive sizing's usual budget: the figures stay under 15,000 triangles with room for the rounds' overshoot. */
    public static final int ADAPTIVE_TRIANGLES = 11_000;

    public RemeshOptions {
        if (!(edgeLength >= 0) || !Double.isFinite(edgeLength)) {
            throw new IllegalArgumentException("edge length must be 0 (derived) or positive and finite, got " + edgeLength);
        }
        if (iterations < 0 || iterations > 100) {
            throw new IllegalArgumentException("iterations must be 0..100, got " + iterations);
        }
        if (fairingSteps < 0 || fairingSteps > 100) {
            throw new IllegalArgumentException("fairing steps must be 0..100, got " + fairingSteps);
        }
        if (triangles < 0 || triangles > 1_000_000) {
            throw new IllegalArgumentException("triangles must be 0 (one length) ..1000000, got " + triangles);
        }
    }

    /** One given length over the whole figure (no adaptive sizing). */
    public RemeshOptions withEdgeLength(double length) {
        return new RemeshOptions(length, iterations, fairingSteps, 0);
    }

    /** One length derived from the figure, the same everywhere (the sizing before the adaptive one). */
    public RemeshOptions withUniformSizing() {
        return new RemeshOptions(edgeLength, iterations, fairingSteps, 0);
    }

    /** A length derived from the figure's curvature for about {@code count} triangles. */
    public RemeshOptions withAdaptiveTriangles(int count) {
        return new RemeshOptions(0, iterations, fairingSteps, count);
    }

    public RemeshOptions withIterations(int k) {
        return new RemeshOptions(edgeLength, k, fairingSteps, triangles);
    }

    public RemeshOptions withFairingSteps(int k) {
        return new RemeshOptions(edgeLength, iterations, k, triangles);
    }
}
