package org.teddyx.geometry.scribble;

import java.util.Locale;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.io.InputLimits;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;

/**
 * Teddy's smoothing (Igarashi et al. 1999, Section 4.3): a scribble over the figure, the figure
 * seen along its z axis, smooths the surface under it. The vertices whose x-y position lies
 * within the brush radius of the scribble (front and back, as the scribble is seen through the
 * figure) take Taubin's two-step smoothing (G. Taubin, "A signal processing approach to fair
 * surface design", SIGGRAPH 1995): a step towards the neighbours' mean, then a slightly larger
 * one away from it, which evens out creases and bumps without shrinking the figure as plain
 * Laplacian smoothing would. The weight falls from 1 on the scribble to 0 at the radius, so the
 * smoothed patch blends into the figure; the rest of the figure does not move.
 */
public final class ScribbleSmoothing {
    /** Taubin's pair: lambda towards the mean, mu away from it, |mu| a little above lambda. */
    static final double LAMBDA = 0.5;
    static final double MU = -0.53;
    /** The brush radius a user gets when giving none, as a share of the figure's size. */
    public static final double DEFAULT_RADIUS_SHARE = 0.05;
    /** The rounds a user gets when giving none: enough to even out a sharp cut's crease. */
    public static final int DEFAULT_ROUNDS = 30;

    private ScribbleSmoothing() {}

    /**
     * The figure smoothed under the scribble.
     *
     * @param radius the brush radius in the figure's units (positive)
     * @param rounds smoothing rounds (each a lambda and a mu step), 1 to 1000
     * @throws IllegalArgumentException for a scribble of fewer than one point, a coordinate that
     * is not finite or out of range, a radius that is not positive or rounds out of range, or a figure that is not
     * a closed manifold; the message is one line
     */
    public static Smoothed smooth(TriangleMesh figure, double[] scribbleX, double[] scribbleY, double radius, int rounds) {
        if (scribbleX.length == 0 || scribbleX.length != scribbleY.length) {
            throw new IllegalArgumentException("the scribble needs at least one point");
        }
        for (int i = 0; i < scribbleX.length; i++) {
            if (!Double.isFinite(scribbleX[i]) || !Double.isFinite(scribbleY[i])) {
                throw new IllegalArgumentException(String.format(Locale.ROOT, "the scribble's point %d is not a finite number (%s, %s)",
                        i + 1, scribbleX[i], scribbleY[i]));
            }
            if (Math.abs(scribbleX[i]) > InputLimits.MAX_COORDINATE || Math.abs(scribbleY[i]) > InputLimits.MAX_COORDINATE) {
                throw new IllegalArgumentException(String.format(Locale.ROOT, "the scribble's point %d (%s, %s) has a coordinate outside %s,"
                        + " the range accepted", i + 1, scribbleX[i], scribbleY[i], InputLimits.COORDINATE_RANGE));
            }
        }
        if (!(radius > 0) || !Double.isFinite(radius)) {
            throw new IllegalArgumentException("the brush radius must be a positive number, got " + radius);
        }
        if (rounds < 1 || rounds > 1000) {
            throw new IllegalArgumentException("the smoothing rounds must be from 1 to 1000, got " + rounds);
        }
        try {
            HalfEdgeMesh.of(figure);
        } catch (NonManifoldMeshException e) {
            throw new IllegalArgumentException("the figure is not a closed manifold mesh: " + e.getMessage());
        }
        int n = figure.vertexCount();
        double[] p = figure.positions().clone();
        double[] weight = new double[n];
        int touched = 0;
        for (int v = 0; v < n; v++) {
            double d = distanceToPolyline(p[3 * v], p[3 * v + 1], scribbleX, scribbleY);
            if (d < radius) {
                double s = d / radius;
                weight[v] = 1 - s * s * (3 - 2 * s); // smoothstep: full on the scribble, none at the radius
                touched++;
            }
        }
        if (touched == 0) {
            throw new IllegalArgumentException("the scribble does not pass over the figure (no vertex within "
                    + String.format(Locale.ROOT, "%.4g", radius) + " of it)");
        }
        int[][] neighbours = VertexRings.of(figure.triangles(), n);
        double[] next = p.clone();
        for (int round = 0; round < rounds; round++) {
            VertexRings.umbrellaStep(p, next, neighbours, weight, LAMBDA);
            VertexRings.umbrellaStep(next, p, neighbours, weight, MU);
        }
        return new Smoothed(figure.withPositions(p), touched); // a painted figure keeps its colours
    }

    static double distanceToPolyline(double qx, double qy, double[] x, double[] y) {
        if (x.length == 1) {
            return Math.hypot(qx - x[0], qy - y[0]);
        }
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i + 1 < x.length; i++) {
            double fx = x[i + 1] - x[i], fy = y[i + 1] - y[i], len2 = fx * fx + fy * fy;
            double s = len2 > 0 ? Math.max(0, Math.min(1, ((qx - x[i]) * fx + (qy - y[i]) * fy) / len2)) : 0;
            best = Math.min(best, Math.hypot(x[i] + s * fx - qx, y[i] + s * fy - qy));
        }
        return best;
    }

    /**
     * The smoothed figure.
     *
     * @param mesh the figure, its triangles as before
     * @param vertices how many vertices the brush reached
     */
    public record Smoothed(TriangleMesh mesh, int vertices) {}
}
