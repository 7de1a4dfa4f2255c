package org.teddyx.geometry.extrusion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.MeshChecker;

class TurnedSilhouetteTest {
    private static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);
    private static final double[] BX = ExtrusionTest.circleX(0, 0, 0.3), BY = ExtrusionTest.circleY(0, 0, 0.3);
    /** The height of the base loop's rim on the unit sphere's top. */
    private static final double RIM = Math.sqrt(1 - 0.3 * 0.3);

    /**
     * The outline of a round-ended arm {@code height} tall (negative: into the figure) standing on
     * the base's rim along +z, its ends at (+-0.3 along {@code e}, RIM), drawn on the screen of a
     * view along {@code sight}: each point moved along the line of sight onto a plane 5 in front
     * of the figure, as the near plane a mouse stroke is read on.
     */
    private static double[] drawnArm(double[] e, double height, double[] sight) {
        int n = 25;
        double[] out = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double a = Math.PI * i / (n - 1);
            double along = -0.3 * Math.cos(a), up = height * Math.sin(a);
            double[] p = {along * e[0], along * e[1], RIM + up};
            double t = -5 - (p[0] * sight[0] + p[1] * sight[1] + p[2] * sight[2]);
            for (int q = 0; q < 3; q++) {
                out[3 * i + q] = p[q] + t * sight[q];
            }
        }
        return out;
    }

    private static double highestNewZ(Extruded e) {
        TriangleMesh m = e.mesh();
        double best = Double.NEGATIVE_INFINITY;
        for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
            best = Math.max(best, m.z(v));
        }
        return best;
    }

    private static double lowestNewZ(Extruded e) {
        TriangleMesh m = e.mesh();
        double best = Double.POSITIVE_INFINITY;
        for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
            best = Math.min(best, m.z(v));
        }
        return best;
    }

    @Test
    void anArmDrawnSideOnInAnyTurnedViewStandsOutOfTheBaseAsHighAsDrawn() {
        Random random = new Random(7);
        for (int k = 0; k < 12; k++) {
            // Seen from the side at a random azimuth about the base's facing direction (+z).
            double psi = 2 * Math.PI * random.nextDouble(), height = 0.4 + 0.6 * random.nextDouble();
            double[] sight = {Math.cos(psi), Math.sin(psi), 0}, e = {-Math.sin(psi), Math.cos(psi), 0};
            TurnedSilhouette.Reading r = TurnedSilhouette.read(SPHERE, BX, BY, drawnArm(e, height, sight), sight);
            String what = "view " + k + " at " + Math.round(Math.toDegrees(psi)) + " degrees, an arm " + height + " tall";
            assertFalse(r.inward(), what + " goes out");
            // The ends land on the loop, across it along the screen's width.
            int n = r.xs().length;
            assertEquals(0, Math.hypot(r.xs()[0] + 0.3 * e[0], r.ys()[0] + 0.3 * e[1]), 0.03, what + ": first end");
            assertEquals(0, Math.hypot(r.xs()[n - 1] - 0.3 * e[0], r.ys()[n - 1] - 0.3 * e[1]), 0.03, what + ": last end");
            Extruded part = Extrusion.extrude(SPHERE, BX, BY, r.xs(), r.ys(), false);
            MeshChecker.assertWellFormed(part.mesh(), what);
            assertEquals(RIM + height, highestNewZ(part), 0.05, what + ": the tip stands as high as drawn");
            assertTrue(MeshQuality.volume(part.mesh()) > MeshQuality.volume(SPHERE), what + ": the figure grows");
        }
    }

    @Test
    void anArmDrawnIntoTheFigureInATurnedViewDigsAsDeepAsDrawn() {
        double[] sight = {0, 1, 0}, e = {1, 0, 0};
        TurnedSilhouette.Reading r = TurnedSilhouette.read(SPHERE, BX, BY, drawnArm(e, -0.7, sight), sight);
        assertTrue(r.inward(), "drawn below the rim, into the figure");
        Extruded well = Digging.dig(SPHERE, BX, BY, r.xs(), r.ys(), false);
        MeshChecker.assertWellFormed(well.mesh(), "the sphere with a well");
        assertEquals(RIM - 0.7, lowestNewZ(well), 0.05, "the well's floor as deep as drawn");
        assertTrue(MeshQuality.volume(well.mesh()) < MeshQuality.volume(SPHERE), "the figure shrinks");
        // (Deeper than the loop is wide: drawn in the loop's own view, a digging stroke must stay inside
        // the loop, so a cavity drawn there reaches at most about 0.6.)
    }

    @Test
    void anObliqueViewReadsTheArmAsItsScreenShowsIt() {
        // Turned 50 degrees from the base's view about x: the arm drawn at its true size on the screen.
        double a = Math.toRadians(50);
        double[] sight = {0, Math.sin(a), -Math.cos(a)}, e = {1, 0, 0};
        double[] up = {0, Math.cos(a), Math.sin(a)};
        // The stroke: ends on the rim as this view shows it, a half circle 0.5 tall along the screen's up.
        int n = 25;
        double[] s = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double t = Math.PI * i / (n - 1), along = -0.3 * Math.cos(t), h = 0.5 * Math.sin(t);
            double[] p = {along, 0, RIM};
            for (int q = 0; q < 3; q++) {
                s[3 * i + q] = p[q] + h * up[q] - 5 * sight[q];
            }
        }
        TurnedSilhouette.Reading r = TurnedSilhouette.read(SPHERE, BX, BY, s, sight);
        assertFalse(r.inward(), "drawn up the screen, away from the figure");
        Extruded part = Extrusion.extrude(SPHERE, BX, BY, r.xs(), r.ys(), false);
        MeshChecker.assertWellFormed(part.mesh(), "the arm from the oblique view");
        assertEquals(RIM + 0.5, highestNewZ(part), 0.05, "the part rises along the base's facing as far as drawn on the screen");
    }

    @Test
    void aViewShowingTheLoopFaceOnOrAStrokeAwayFromTheLoopIsRefusedInOneLine() {
        double a = Math.toRadians(8);
        double[] nearlyFaceOn = {0, Math.sin(a), -Math.cos(a)};
        InvalidExtrusionException e = assertThrows(InvalidExtrusionException.class,
                () -> TurnedSilhouette.read(SPHERE, BX, BY, drawnArm(new double[] {1, 0, 0}, 0.5, nearlyFaceOn), nearlyFaceOn));
        assertTrue(e.getMessage().contains("face on"), e.getMessage());
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        // Turned half round, the loop is seen face on from behind: no side view either.
        double[] behind = {0, Math.sin(a), Math.cos(a)};
        e = assertThrows(InvalidExtrusionException.class,
                () -> TurnedSilhouette.read(SPHERE, BX, BY, drawnArm(new double[] {1, 0, 0}, 0.5, behind), behind));
        assertTrue(e.getMessage().contains("face on"), e.getMessage());
        double[] sight = {0, 1, 0};
        double[] away = drawnArm(new double[] {1, 0, 0}, 0.5, sight);
        away[2] += 0.6; // the first end lifted well off the rim as the side view shows it
        e = assertThrows(InvalidExtrusionException.class, () -> TurnedSilhouette.read(SPHERE, BX, BY, away, sight));
        assertTrue(e.getMessage().contains("first point"), e.getMessage());
        e = assertThrows(InvalidExtrusionException.class,
                () -> TurnedSilhouette.read(SPHERE, new double[] {5, 6, 5}, new double[] {5, 5, 6}, drawnArm(new double[] {1, 0, 0}, 0.5, sight), sight));
        assertTrue(e.getMessage().contains("misses the figure"), e.getMessage());
    }
}
