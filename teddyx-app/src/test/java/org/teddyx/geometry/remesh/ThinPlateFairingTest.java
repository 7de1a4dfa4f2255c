package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;

/**
 * The thin-plate blend over a cap of a sphere with a dent pressed into it: its free vertices
 * minimise the sum of squared umbrella vectors over them and their held neighbours (measured
 * here from the definition, not the solver's operator), and the three coordinates are solved
 * independently (the figure turned a quarter about z gives the blend turned the same way, to
 * the last digit).
 */
class ThinPlateFairingTest {
    private static final TriangleMesh BALL = Icosphere.create(3, 1);

    @Test
    void theFreeVerticesMinimiseTheUmbrellaEnergyAndTheCoordinatesAreSolvedApart() {
        double[] p = BALL.positions().clone();
        int n = BALL.vertexCount();
        boolean[] free = new boolean[n];
        double[] anchor = new double[3 * n], weight = new double[n];
        for (int v = 0; v < n; v++) {
            free[v] = p[3 * v + 2] > 0.6;
            if (free[v]) {
                p[3 * v + 2] -= 0.3 * (p[3 * v + 2] - 0.6); // the dent
                weight[v] = p[3 * v] > 0 ? 0.5 : 0; // half of the cap drawn to where it is
            }
        }
        System.arraycopy(p, 0, anchor, 0, p.length);
        double[] faired = fair(p, free, anchor, weight);
        int[][] rings = VertexRings.of(BALL.triangles(), n);
        double e0 = energy(faired, rings, free, anchor, weight);
        assertTrue(e0 < energy(p, rings, free, anchor, weight), "the blend is smoother than the dent");
        for (int v = 0; v < n; v++) {
            for (int k = 0; k < 3 && free[v]; k++) {
                for (double step : new double[] {1e-4, -1e-4}) {
                    double[] moved = faired.clone();
                    moved[3 * v + k] += step;
                    double e = energy(moved, rings, free, anchor, weight);
                    assertTrue(e >= e0 - 1e-12 * Math.max(1, e0), "moving vertex " + v + " along " + k + " lowers the energy: " + e + " < " + e0);
                }
            }
        }
        // Turned a quarter about z: x -> y, y -> -x.
        double[] turned = turn(p), turnedAnchor = turn(anchor);
        assertArrayEquals(turn(faired), fair(turned, free, turnedAnchor, weight), "each coordinate solved on its own");
    }

    private static double[] fair(double[] p, boolean[] free, double[] anchor, double[] weight) {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(BALL.withPositions(p));
        ThinPlateFairing.fair(mesh, free, anchor, weight);
        return mesh.copyPositions();
    }

    /** The squared umbrellas of the free vertices and their neighbours, plus each free vertex's weighted pull. */
    private static double energy(double[] p, int[][] rings, boolean[] free, double[] anchor, double[] weight) {
        boolean[] row = new boolean[free.length];
        for (int v = 0; v < free.length; v++) {
            if (free[v]) {
                row[v] = true;
                for (int w : rings[v]) {
                    row[w] = true;
                }
            }
        }
        double e = 0;
        for (int v = 0; v < free.length; v++) {
            for (int k = 0; k < 3; k++) {
                if (row[v]) {
                    double sum = 0;
                    for (int w : rings[v]) {
                        sum += p[3 * w + k];
                    }
                    double u = sum / rings[v].length - p[3 * v + k];
                    e += u * u;
                }
                if (free[v]) {
                    double d = p[3 * v + k] - anchor[3 * v + k];
                    e += weight[v] * d * d;
                }
            }
        }
        return e;
    }

    private static double[] turn(double[] p) {
        double[] out = p.clone();
        for (int i = 0; i < p.length; i += 3) {
            out[i] = -p[i + 1];
            out[i + 1] = p[i];
        }
        return out;
    }
}
