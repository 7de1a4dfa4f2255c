package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexRings;
import org.teddyx.testing.EditedRegion;
import org.teddyx.testing.MeshChecker;

class SeamRemesherTest {
    /**
     * A unit ball with its cap beyond x = 0.3 pressed flat onto that plane: a crease of
     * acos(0.3), 72.5 degrees, round the circle where the flat meets the sphere.
     */
    private static TriangleMesh pressedBall() {
        TriangleMesh ball = Icosphere.create(4, 1.0);
        double[] p = ball.positions().clone();
        for (int v = 0; v < ball.vertexCount(); v++) {
            if (p[3 * v] > 0.3) {
                p[3 * v] = 0.3;
            }
        }
        return new TriangleMesh(p, ball.triangles());
    }

    private static boolean[] crease(TriangleMesh m) {
        int[][] rings = VertexRings.of(m.triangles(), m.vertexCount());
        boolean[] seam = new boolean[m.vertexCount()];
        for (int v = 0; v < seam.length; v++) {
            for (int w : rings[v]) {
                seam[v] |= m.x(v) == 0.3 && m.x(w) < 0.3;
            }
        }
        return seam;
    }

    @Test
    void aCreaseBecomesARoundedBlendOfEvenTrianglesAndTheRestStaysExactlyAsItWas() {
        TriangleMesh pressed = pressedBall();
        MeshQuality before = MeshQuality.of(pressed);
        assertTrue(before.dihedralMax() > 60, "the pressed ball's crease: " + before.dihedralMax());
        SeamRemesher.Remeshed r = SeamRemesher.remesh(pressed, crease(pressed), 6);
        MeshChecker.assertWellFormed(r.mesh(), "the pressed ball, its crease blended");
        MeshQuality after = MeshQuality.of(r.mesh());
        // Measured: 66 degrees before, 16.3 after (19.0 with the band of six rings and the pull
        // growing as the fourth power); smallest-angle p5 42.8.
        assertTrue(after.dihedralMax() < 17.5, "the crease of " + before.dihedralMax() + " degrees is " + after.dihedralMax());
        assertTrue(after.minAngleP5() > 40, "smallest-angle p5 " + after.minAngleP5());
        EditedRegion edited = EditedRegion.of(pressed, r.mesh());
        assertEquals(0, edited.foreignKeptFaces(), "every face away from the crease is the ball's own");
        // The vertices said to be kept stand exactly where the ball's did; the rest are the edited region.
        java.util.Set<String> old = new java.util.HashSet<>();
        for (int v = 0; v < pressed.vertexCount(); v++) {
            old.add(pressed.x(v) + " " + pressed.y(v) + " " + pressed.z(v));
        }
        TriangleMesh m = r.mesh();
        int kept = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            if (r.kept()[v]) {
                kept++;
                assertTrue(old.contains(m.x(v) + " " + m.y(v) + " " + m.z(v)), "kept vertex " + v + " has moved");
                assertEquals(m.x(v), pressed.x(r.source()[v]), "kept vertex " + v + " is its source");
            }
        }
        assertTrue(kept > pressed.vertexCount() / 2, kept + " of " + pressed.vertexCount() + " vertices kept");
        // Rounding the convex crease takes a little volume, never adds any.
        double v0 = MeshQuality.volume(pressed), v1 = MeshQuality.volume(m);
        assertTrue(v1 < v0 && v1 > 0.97 * v0, "volume " + v0 + " -> " + v1);
    }
}
