package org.teddyx.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.teddyx.testing.TestFigures;

/** The quality figures on meshes whose answers are known by construction. */
class MeshQualityTest {
    @Test
    void anIcosahedronHasEquilateralFacesAndOneDihedralAngle() {
        MeshQuality q = MeshQuality.of(Shapes.icosphere(0, 1));
        // Neighbouring face normals meet at 180 degrees less the interior dihedral angle acos(-sqrt 5 / 3).
        double dihedral = Math.toDegrees(Math.acos(Math.sqrt(5) / 3));
        assertEquals(20, q.triangles());
        assertTrue(q.closed() && q.manifold());
        assertEquals(2, q.eulerCharacteristic());
        assertEquals(0, q.genus());
        assertEquals(60, q.minAngle(), 1e-9);
        assertEquals(60, q.minAngleP5(), 1e-9);
        assertEquals(dihedral, q.dihedralP95(), 1e-9);
        assertEquals(dihedral, q.dihedralP99(), 1e-9);
        assertEquals(dihedral, q.dihedralMax(), 1e-9);
        assertEquals(0, q.edgeSpread(), 1e-12);
        double edge = 4 / Math.sqrt(10 + 2 * Math.sqrt(5));
        assertEquals(5.0 / 12 * (3 + Math.sqrt(5)) * edge * edge * edge, q.volume(), 1e-12);
        assertEquals(0, q.zeroAreaFaces());
        assertEquals(0, q.invertedFaces());
    }

    @Test
    void aCubeCutIntoTrianglesHasFlatDiagonalsAndRightAngledEdges() {
        MeshQuality q = MeshQuality.of(TestFigures.box(1));
        assertEquals(12, q.triangles());
        assertEquals(0, q.genus());
        assertEquals(45, q.minAngle(), 1e-9);
        // 6 face diagonals at 0 degrees and 12 cube edges at 90: the 95th percentile and the maximum are 90.
        assertEquals(90, q.dihedralP95(), 1e-9);
        assertEquals(90, q.dihedralMax(), 1e-9);
        double mean = (12 * 2 + 6 * 2 * Math.sqrt(2)) / 18;
        double var = (12 * 4 + 6 * 8) / 18.0 - mean * mean;
        assertEquals(Math.sqrt(var) / mean, q.edgeSpread(), 1e-12);
        assertEquals(8, q.volume(), 1e-12);
        assertEquals(0, q.invertedFaces());
    }

    @Test
    void aFinerCubeHasMostDihedralsFlat() {
        // 4 x 4 squares a side: 6 * 16 diagonals and 6 * 24 grid edges are flat, 12 * 4 cube edges are not.
        MeshQuality q = MeshQuality.of(TestFigures.box(4));
        assertEquals(90, q.dihedralMax(), 1e-9);
        assertEquals(90, q.dihedralP95(), 1e-9); // 48 of 288 edges (17 %) stand at 90 degrees
        assertEquals(0, MeshQuality.of(TestFigures.box(16)).dihedralP95(), 1e-9); // 192 of 4608 edges (4 %)
    }

    @Test
    void aFiguresVolumeIsTheSameFarFromTheOrigin() {
        // About the origin each face's term is some 1e21 here and their sum cancels to 1: the
        // digits of the unit cube's volume were lost (the sum about the origin was off by 1e5).
        TriangleMesh cube = TestFigures.box(2);
        double[] p = cube.positions().clone();
        for (int i = 0; i < p.length; i++) {
            p[i] += 1e7;
        }
        assertEquals(MeshQuality.volume(cube), MeshQuality.volume(cube.withPositions(p)), 1e-6);
    }

    @Test
    void aVertexMovedOntoTheOppositeSideMakesExactlyOneZeroAreaFace() {
        double[] p = TestFigures.box(1).positions();
        int[] f = TestFigures.box(1).triangles();
        // A top triangle: move its right-angled corner to the middle of the opposite side.
        int t = topTriangle(p, f);
        int corner = -1;
        for (int c = 0; c < 3; c++) {
            int a = f[3 * t + (c + 1) % 3], b = f[3 * t + (c + 2) % 3];
            if (Math.abs(dist(p, a, b) - 2 * Math.sqrt(2)) < 1e-12) {
                corner = c;
                p[3 * f[3 * t + c]] = (p[3 * a] + p[3 * b]) / 2;
                p[3 * f[3 * t + c] + 1] = (p[3 * a + 1] + p[3 * b + 1]) / 2;
            }
        }
        assertTrue(corner >= 0);
        MeshQuality q = MeshQuality.of(new TriangleMesh(p, f));
        assertEquals(1, q.zeroAreaFaces());
        assertEquals(0, q.minAngle(), 1e-9);
        assertTrue(q.closed() && q.manifold());
        assertEquals(0, MeshQuality.of(TestFigures.box(1)).zeroAreaFaces());
    }

    @Test
    void aVertexDraggedPastItsNeighboursTurnsTheFacesItFoldsOver() {
        TriangleMesh box = TestFigures.box(4);
        double[] p = box.positions();
        int[] f = box.triangles();
        int moved = -1;
        for (int v = 0; v < p.length / 3; v++) {
            if (Math.abs(p[3 * v] + 0.5) < 1e-12 && Math.abs(p[3 * v + 1] + 0.5) < 1e-12 && p[3 * v + 2] == 1) {
                moved = v;
            }
        }
        p[3 * moved] = 0.3;
        p[3 * moved + 1] = -0.4;
        // The oracle: on the top face every well-oriented triangle faces +z.
        int down = 0;
        for (int t = 0; t < f.length / 3; t++) {
            if (p[3 * f[3 * t] + 2] == 1 && p[3 * f[3 * t + 1] + 2] == 1 && p[3 * f[3 * t + 2] + 2] == 1) {
                double[] n = normal(p, f, t);
                if (n[2] < 0) {
                    down++;
                }
            }
        }
        assertTrue(down > 0);
        MeshQuality q = MeshQuality.of(new TriangleMesh(p, f));
        assertEquals(down, q.invertedFaces());
        assertTrue(q.dihedralMax() > 150, "a fold-over's dihedral " + q.dihedralMax());
        assertEquals(0, MeshQuality.of(Shapes.icosphere(3, 1)).invertedFaces());
    }

    @Test
    void aTorusHasGenusOneAndAnOpenStripIsNotClosed() {
        int n = 12, m = 8;
        double[] p = new double[3 * n * m];
        int[] f = new int[6 * n * m];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < m; j++) {
                double u = 2 * Math.PI * i / n, w = 2 * Math.PI * j / m;
                int v = i * m + j;
                p[3 * v] = (3 + Math.cos(w)) * Math.cos(u);
                p[3 * v + 1] = (3 + Math.cos(w)) * Math.sin(u);
                p[3 * v + 2] = Math.sin(w);
                int a = v, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
                int k = 6 * v;
                f[k] = a;
                f[k + 1] = b;
                f[k + 2] = c;
                f[k + 3] = a;
                f[k + 4] = c;
                f[k + 5] = d;
            }
        }
        MeshQuality q = MeshQuality.of(new TriangleMesh(p, f));
        assertTrue(q.closed() && q.manifold());
        assertEquals(0, q.eulerCharacteristic());
        assertEquals(1, q.genus());
        MeshQuality open = MeshQuality.of(new TriangleMesh(p, java.util.Arrays.copyOf(f, f.length - 6)));
        assertFalse(open.closed());
        assertEquals(-1, open.genus());
    }

    private static int topTriangle(double[] p, int[] f) {
        for (int t = 0; t < f.length / 3; t++) {
            if (p[3 * f[3 * t] + 2] == 1 && p[3 * f[3 * t + 1] + 2] == 1 && p[3 * f[3 * t + 2] + 2] == 1) {
                return t;
            }
        }
        throw new AssertionError("no top triangle");
    }

    private static double dist(double[] p, int a, int b) {
        return Math.sqrt(Math.pow(p[3 * a] - p[3 * b], 2) + Math.pow(p[3 * a + 1] - p[3 * b + 1], 2)
                + Math.pow(p[3 * a + 2] - p[3 * b + 2], 2));
    }

    private static double[] normal(double[] p, int[] f, int t) {
        int a = 3 * f[3 * t], b = 3 * f[3 * t + 1], c = 3 * f[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        return new double[] {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    }
}
