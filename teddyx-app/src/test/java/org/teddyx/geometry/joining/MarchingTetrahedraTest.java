package org.teddyx.geometry.joining;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.MeshChecker;

class MarchingTetrahedraTest {
    @Test
    void theZeroSurfaceOfABallsDistanceIsAClosedOutwardSphereOfItsVolume() {
        SampleGrid grid = SampleGrid.covering(new double[] {-1, -1, -1, 1, 1, 1}, 0.3, 0.07);
        double[] f = new double[grid.points()];
        for (int k = 0; k < grid.nz(); k++) {
            for (int j = 0; j < grid.ny(); j++) {
                for (int i = 0; i < grid.nx(); i++) {
                    f[grid.index(i, j, k)] = Math.sqrt(grid.x(i) * grid.x(i) + grid.y(j) * grid.y(j) + grid.z(k) * grid.z(k)) - 1;
                }
            }
        }
        TriangleMesh sphere = MarchingTetrahedra.extract(grid, f);
        MeshChecker.assertWellFormed(sphere, "the extracted sphere");
        double volume = MeshQuality.volume(sphere);
        assertTrue(volume > 0, "it faces outwards");
        assertEquals(4.0 / 3 * Math.PI, volume, 0.02 * 4.0 / 3 * Math.PI);
    }

    @Test
    void twoBallsThatTouchNowhereGiveTwoClosedSurfacesAndThoseThatOverlapOne() {
        SampleGrid grid = SampleGrid.covering(new double[] {-1, -1, -1, 3.5, 1, 1}, 0.3, 0.1);
        for (double d : new double[] {2.5, 1.5}) {
            double[] f = new double[grid.points()];
            for (int k = 0; k < grid.nz(); k++) {
                for (int j = 0; j < grid.ny(); j++) {
                    for (int i = 0; i < grid.nx(); i++) {
                        double x = grid.x(i), y = grid.y(j), z = grid.z(k);
                        f[grid.index(i, j, k)] = Math.min(Math.sqrt(x * x + y * y + z * z), Math.sqrt((x - d) * (x - d) + y * y + z * z)) - 1;
                    }
                }
            }
            MeshQuality q = MeshQuality.of(MarchingTetrahedra.extract(grid, f));
            assertTrue(q.closed() && q.manifold(), "balls " + d + " apart");
            // Euler characteristic 2 per sphere.
            assertEquals(d > 2 ? 4 : 2, q.eulerCharacteristic(), "balls " + d + " apart");
        }
    }
}
