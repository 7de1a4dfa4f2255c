package org.teddyx.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.TriangleMesh;

class HapticCursorRendererTest {
    @Test
    void theArrowIsAClosedOutwardSolidWithThePrismPlusPyramidVolume() {
        int sides = 24;
        TriangleMesh a = HapticCursorRenderer.unitArrow(sides);
        // Every directed edge appears once and its reverse once: closed and consistently wound.
        Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < a.triangleCount(); t++) {
            for (int c = 0; c < 3; c++) {
                long u = a.corner(t, c), v = a.corner(t, (c + 1) % 3);
                directed.merge(u << 32 | v, 1, Integer::sum);
            }
        }
        for (Map.Entry<Long, Integer> e : directed.entrySet()) {
            long u = e.getKey() >>> 32, v = e.getKey() & 0xffffffffL;
            assertEquals(1, e.getValue(), "edge " + u + "-" + v + " used twice in one direction");
            assertEquals(1, directed.getOrDefault(v << 32 | u, 0), "edge " + u + "-" + v + " has no twin");
        }
        assertEquals(2, a.vertexCount() - directed.size() / 2 + a.triangleCount(), "Euler characteristic");
        double volume = 0;
        for (int t = 0; t < a.triangleCount(); t++) {
            int p = a.corner(t, 0), q = a.corner(t, 1), r = a.corner(t, 2);
            volume += (a.x(p) * (a.y(q) * a.z(r) - a.z(q) * a.y(r)) - a.y(p) * (a.x(q) * a.z(r) - a.z(q) * a.x(r))
                    + a.z(p) * (a.x(q) * a.y(r) - a.y(q) * a.x(r))) / 6;
        }
        double polygonArea = sides / 2.0 * Math.sin(2 * Math.PI / sides);   // per unit radius squared
        double expected = polygonArea * 0.25 * 0.25 * 0.7 + polygonArea * 0.6 * 0.6 * 0.3 / 3;
        assertEquals(expected, volume, 1e-12, "positive: wound outward");
    }

    @Test
    void theArrowTipLiesAlongTheForceInProportionToTheMaximum() {
        CursorSnapshot half = new CursorSnapshot(1, 2, 3, 0.1, 0, 4, 0, 8, false);
        double[] tip = HapticCursorRenderer.arrowTip(half);
        // Sphere radius 0.1 plus half of the full-force length of 5 radii.
        assertArrayEquals(new double[] {1, 2 + 0.1 + 0.25, 3}, tip, 1e-12);
        CursorSnapshot over = new CursorSnapshot(0, 0, 0, 0.1, 0, 0, -80, 8, true);
        assertArrayEquals(new double[] {0, 0, -0.6}, HapticCursorRenderer.arrowTip(over), 1e-12, "capped at the maximum");
    }

    @Test
    void aCursorSnapshotWithNonFiniteValuesIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new CursorSnapshot(Double.NaN, 0, 0, 0.1, 0, 0, 0, 8, false));
        assertThrows(IllegalArgumentException.class, () -> new CursorSnapshot(0, 0, 0, 0, 0, 0, 0, 8, false));
    }
}
