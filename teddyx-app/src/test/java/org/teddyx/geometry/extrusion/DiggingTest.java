package org.teddyx.geometry.extrusion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.EditedRegion;
import org.teddyx.testing.MeshChecker;

class DiggingTest {
    private static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);

    @Test
    void randomCavitiesInInflatedBlobsGiveAClosedGenusZeroFigureThatShrinksOrAreRefusedAsBreakingThrough() {
        // Cavities 15-95 % as deep as the figure is thick under the base's middle (measured along
        // z, the cavity going along the base's facing direction): the deep ones near a thin edge
        // come near the far side and are refused; the rest are well formed, with no self-intersection.
        Random random = new Random(11);
        int dug = 0, refused = 0, smooth = 0;
        double worstDihedral = 0, worstP5 = 180;
        for (FigureStrokes.Named blob : FigureStrokes.blobs(41, 10)) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            for (int trial = 0; trial < 4; trial++) {
                boolean back = random.nextBoolean();
                Drawn arm = Drawn.random(random, figure, back);
                double thick = Drawn.height(figure, arm.foot[0], arm.foot[1], false) - Drawn.height(figure, arm.foot[0], arm.foot[1], true);
                Drawn drawn = arm.cavity((0.15 + 0.8 * random.nextDouble()) * thick, 0.5 * random.nextDouble());
                String what = blob.name() + " #" + trial + (back ? " (back)" : " (front)");
                Extruded e;
                try {
                    e = Digging.dig(figure, drawn.baseX, drawn.baseY, drawn.silX, drawn.silY, back);
                } catch (InvalidExtrusionException x) {
                    assertTrue(x.getMessage().contains("would break through"), what + ": " + x.getMessage());
                    refused++;
                    continue;
                }
                dug++;
                MeshChecker.assertWellFormed(e.mesh(), what + " dug");
                double v0 = MeshQuality.volume(figure), v1 = MeshQuality.volume(e.mesh());
                assertTrue(v1 < v0, what + ": the volume shrinks, " + v0 + " -> " + v1);
                double size = ExtrusionTest.diagonal(figure);
                assertEquals(drawn.reach, depth(e), 0.05 * size, what + ": the cavity is as deep as the silhouette");
                MeshQuality q = MeshQuality.of(e.mesh());
                worstDihedral = Math.max(worstDihedral, q.dihedralMax());
                worstP5 = Math.min(worstP5, q.minAngleP5());
                // The cavity and the figure round its lip remeshed onto a rounded blend; measured
                // over the 39 dug: largest dihedral angle 37.8 at worst (59.8 before), smallest-angle
                // p5 43.7 at least (21.4), spread 0.25 at most, dihedral p99 over the edited region
                // 10.6-19.1 (15.0-26.8 with a blend of six rings whatever the crease), 12 of the 39
                // within the bound of 15. With the band's edges shorter at the lip (0.6 of its length,
                // SeamRemesher.AT_SEAM) the p99 is 9.4-17.4, 29 of the 39 within 15, and the spread
                // 0.34 at most, under the figure bound of 0.35.
                assertTrue(q.dihedralMax() < 45, what + ": largest dihedral angle " + q.dihedralMax());
                assertTrue(q.minAngleP5() > 40, what + ": smallest-angle p5 " + q.minAngleP5());
                assertTrue(q.edgeSpread() < 0.35, what + ": edge-length spread " + q.edgeSpread());
                EditedRegion edited = EditedRegion.of(figure, e.mesh());
                assertTrue(edited.dihedralP99() < 18, what + ": dihedral p99 over the edited region " + edited.dihedralP99());
                smooth += edited.dihedralP99() <= 15 ? 1 : 0;
                assertEquals(0, edited.foreignKeptFaces(), what + ": faces away from the cavity are the figure's, exactly");
            }
        }
        System.out.printf("dug %d, refused %d; largest dihedral %.1f, smallest-angle p5 %.1f%n", dug, refused, worstDihedral, worstP5);
        assertTrue(dug >= 30, dug + " of 40 cavities dug, " + refused + " refused");
        assertTrue(smooth >= 25, smooth + " of " + dug + " cavities within the figure bound of 15 degrees over the edited region");
    }

    /**
     * How deep the cavity goes: its farthest new vertex from the plane of its rim (the figure's
     * vertices sharing a triangle with a new one), the plane through the rim's centre across the
     * rim's vector area.
     */
    private static double depth(Extruded e) {
        TriangleMesh m = e.mesh();
        int first = m.vertexCount() - e.newVertices();
        java.util.Set<Integer> rim = new java.util.HashSet<>();
        double[] n = new double[3];
        for (int t = 0; t < m.triangleCount(); t++) {
            int fresh = 0;
            for (int k = 0; k < 3; k++) {
                fresh += m.corner(t, k) >= first ? 1 : 0;
            }
            if (fresh == 0 || fresh == 3) {
                continue;
            }
            for (int k = 0; k < 3; k++) {
                if (m.corner(t, k) < first) {
                    rim.add(m.corner(t, k));
                }
            }
        }
        double[] c = new double[3];
        for (int v : rim) {
            c[0] += m.x(v) / rim.size();
            c[1] += m.y(v) / rim.size();
            c[2] += m.z(v) / rim.size();
        }
        // The vector area of the new surface: a disc's normal, the cavity's direction.
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.corner(t, 0), b = m.corner(t, 1), d = m.corner(t, 2);
            if (a < first && b < first && d < first) {
                continue;
            }
            double ux = m.x(b) - m.x(a), uy = m.y(b) - m.y(a), uz = m.z(b) - m.z(a);
            double wx = m.x(d) - m.x(a), wy = m.y(d) - m.y(a), wz = m.z(d) - m.z(a);
            n[0] += uy * wz - uz * wy;
            n[1] += uz * wx - ux * wz;
            n[2] += ux * wy - uy * wx;
        }
        double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), deepest = 0;
        for (int v = first; v < m.vertexCount(); v++) {
            deepest = Math.max(deepest, Math.abs(((m.x(v) - c[0]) * n[0] + (m.y(v) - c[1]) * n[1] + (m.z(v) - c[2]) * n[2]) / len));
        }
        return deepest;
    }

    @Test
    void aStraightSilhouetteIntoASpheresTopDigsACylinderOfTheBasesRadiusAsDeepAsDrawn() {
        // The base a circle of radius 0.3 around the top (+z); the silhouette a U 0.6 wide and
        // 0.8 deep with a round bottom: a well 0.8 deep below the base's rim.
        double[] sx = {-0.3, -0.3, -0.2, 0, 0.2, 0.3, 0.3}, sy = {0, 0.6, 0.75, 0.8, 0.75, 0.6, 0};
        Extruded e = Digging.dig(SPHERE, ExtrusionTest.circleX(0, 0, 0.3), ExtrusionTest.circleY(0, 0, 0.3), sx, sy, false);
        TriangleMesh m = e.mesh();
        MeshChecker.assertWellFormed(m, "the sphere with a well");
        double base = Math.sqrt(1 - 0.3 * 0.3);
        double lowest = Double.POSITIVE_INFINITY;
        for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
            lowest = Math.min(lowest, m.z(v));
        }
        assertEquals(base - 0.8, lowest, 0.03, "the well's floor lies 0.8 below the base's rim");
        // Between the lip and the floor, the well is a cylinder of the base's radius about the z axis.
        int counted = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            if (m.z(v) < base - 0.25 && m.z(v) > base - 0.5) {
                if (Math.hypot(m.x(v), m.y(v)) < 0.6) {
                    assertEquals(0.3, Math.hypot(m.x(v), m.y(v)), 0.02, "vertex " + v + " at height " + m.z(v));
                    counted++;
                }
            }
        }
        assertTrue(counted > 50, counted + " vertices along the well");
        // The well's axis is empty: a point on it is outside the solid (an odd number of surfaces above it
        // would say inside), and the sphere's volume less about a cylinder's.
        assertFalse(new FigureShadow(m).inside(0.01, 0.02, base - 0.4), "the well's middle is hollow");
        assertTrue(new FigureShadow(m).inside(0.01, 0.02, base - 1.0), "below the floor is solid");
        double cylinder = Math.PI * 0.09 * 0.8;
        assertEquals(MeshQuality.volume(SPHERE) - cylinder, MeshQuality.volume(m), 0.25 * cylinder, "the sphere less about a well's volume");
    }

    @Test
    void aCavityThatWouldReachTheFarSideIsRefusedInOneLine() {
        // The sphere is 1.95 thick under the base's rim; a well 1.93 deep would come within 0.03 of
        // the far side, under half an edge length (0.04), and one 1.85 deep stays 0.1 clear of it.
        double[] bx = ExtrusionTest.circleX(0, 0, 0.3), by = ExtrusionTest.circleY(0, 0, 0.3);
        double[] ox = {-0.3, -0.3, 0, 0.3, 0.3}, oy = {0, 1.75, 1.85, 1.75, 0};
        MeshChecker.assertWellFormed(Digging.dig(SPHERE, bx, by, ox, oy, false).mesh(), "the sphere with a well 0.1 clear of its far side");
        double[] sx = {-0.3, -0.3, 0, 0.3, 0.3}, sy = {0, 1.83, 1.93, 1.83, 0};
        InvalidExtrusionException through = assertThrows(InvalidExtrusionException.class,
                () -> Digging.dig(SPHERE, ExtrusionTest.circleX(0, 0, 0.3), ExtrusionTest.circleY(0, 0, 0.3), sx, sy, false));
        assertTrue(through.getMessage().contains("would break through"), through.getMessage());
        assertTrue(!through.getMessage().contains("\n"), "one line: " + through.getMessage());
        // A well leaning sideways out through the sphere's side is refused the same way.
        double[] lx = {-0.3, 0.9, 1.4, 1.3, 0.3}, ly = {0, 0.6, 0.9, 0.5, 0};
        InvalidExtrusionException side = assertThrows(InvalidExtrusionException.class,
                () -> Digging.dig(SPHERE, ExtrusionTest.circleX(0, 0, 0.3), ExtrusionTest.circleY(0, 0, 0.3), lx, ly, false));
        assertTrue(side.getMessage().contains("would break through"), side.getMessage());
    }

    @Test
    void aSilhouetteThatStaysInsideTheBaseLoopGoesInwardAndOneThatLeavesItDoesNot() {
        double[] bx = ExtrusionTest.circleX(0, 0, 0.3), by = ExtrusionTest.circleY(0, 0, 0.3);
        assertTrue(Digging.goesInward(bx, by, new double[] {-0.3, -0.2, 0, 0.2, 0.3}, new double[] {0, 0.1, 0.2, 0.1, 0}));
        assertFalse(Digging.goesInward(bx, by, new double[] {-0.3, -0.3, 0, 0.3, 0.3}, new double[] {0, 0.5, 0.6, 0.5, 0}));
        // Ends a little outside the loop, as a hand draws them, do not count.
        assertTrue(Digging.goesInward(bx, by, new double[] {-0.32, -0.25, -0.1, 0, 0.1, 0.25, 0.31},
                new double[] {0, 0.05, 0.15, 0.2, 0.15, 0.05, 0}));
    }
}
