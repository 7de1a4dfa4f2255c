package org.teddyx.geometry.remesh;

/**
 * How the figure is remeshed.
 *
 * @param edgeLength the target edge length; 0 derives it from the figure ({@link IsotropicRemesher#targetEdgeLength})
 * @param iterations rounds of split, collapse, flip, relax and project (Botsch and Kobbelt use 5-10)
 * @param fairingSteps rounds of volume-keeping Taubin smoothing after the last round
 */
public record RemeshOptions(double edgeLength, int iterations, int fairingSteps) {
    /** A target derived from the figure, 8 rounds, 10 fairing steps (enough to smooth the inflation's ribs away, see docs/inflation.md). */
    public static final RemeshOptions DEFAULT = new RemeshOptions(0, 8, 10);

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
    }

    public RemeshOptions withEdgeLength(double length) {
        return new RemeshOptions(length, iterations, fairingSteps);
    }

    public RemeshOptions withIterations(int k) {
        return new RemeshOptions(edgeLength, k, fairingSteps);
    }

    public RemeshOptions withFairingSteps(int k) {
        return new RemeshOptions(edgeLength, iterations, k);
    }
}
