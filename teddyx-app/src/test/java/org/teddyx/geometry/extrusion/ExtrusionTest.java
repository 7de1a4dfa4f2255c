package org.teddyx.geometry.extrusion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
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

class ExtrusionTest {
    private static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);

    @Test
    void randomBasesAndSilhouettesOverInflatedBlobsGiveAClosedGenusZeroFigureThatGrowsAndReachesAsFarAsTheSilhouette() {
        Random random = new Random(5);
        for (FigureStrokes.Named blob : FigureStrokes.blobs(13, 10)) {
            requireSoundExtrusion(random, blob, 1, 0.05, 48, 40);
        }
    }

    @Test
    void boldBasesLongArmsAndStrongLeansStayClosedAndManifoldToo() {
        // Bases up to 21 % of the figure's x-y diagonal, arms up to 77 % of it, bending up to half their length aside.
        Random random = new Random(17);
        for (FigureStrokes.Named blob : FigureStrokes.blobs(29, 6)) {
            requireSoundExtrusion(random, blob, 2.5, 0.08, 40, 38);
        }
    }

    /**
     * One random extrusion is well formed, grows the figure, reaches as far as its silhouette within
     * {@code reach} of the figure's size, has no dihedral angle over {@code crease} degrees and a
     * smallest-angle p5 over {@code smallest}.
     */
    private static void requireSoundExtrusion(Random random, FigureStrokes.Named blob, double bold, double reach, double crease,
            double smallest) {
        TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
        boolean back = random.nextBoolean();
        Drawn drawn = Drawn.random(random, figure, back, bold);
        Extruded e = Extrusion.extrude(figure, drawn.baseX, drawn.baseY, drawn.silX, drawn.silY, back);
        String what = blob.name() + (back ? " (back)" : " (front)");
        MeshChecker.assertWellFormed(e.mesh(), what + " extruded");
        double v0 = MeshQuality.volume(figure), v1 = MeshQuality.volume(e.mesh());
        assertTrue(v1 > v0, what + ": the volume grows, " + v0 + " -> " + v1);
        double size = diagonal(figure);
        // Measured on 40 cases of each kind: within 2.4 % of the figure's size, 4.9 % for the bold ones.
        assertEquals(drawn.reach, drawn.partReach(e), reach * size, what + ": the new part reaches as far as the silhouette");
        // The part and the figure round its joint are remeshed onto a rounded blend. Measured:
        // largest dihedral angle 37.2 at worst (58.4 before), 32.9 bold (39.2); smallest-angle p5
        // 43.8 at least (was 15-20), 43.7 bold; spread 0.26 at most, 0.28 bold; dihedral p99 over
        // the edited region 11.3-18.4, 11.1-15.7 bold (14.6-21.1 and 13.9-19.3 with a blend of six
        // rings whatever the crease; the blobs' own p99 is 12-14). The band's edges shorter at the
        // joint (SeamRemesher.AT_SEAM) raise the spread to 0.34 at most, under the bound of 0.35.
        MeshQuality q = MeshQuality.of(e.mesh());
        assertTrue(q.dihedralMax() < crease, what + ": largest dihedral angle " + q.dihedralMax());
        assertTrue(q.minAngleP5() > smallest, what + ": smallest-angle p5 " + q.minAngleP5());
        assertTrue(q.edgeSpread() < 0.35, what + ": edge-length spread " + q.edgeSpread());
        EditedRegion edited = EditedRegion.of(figure, e.mesh());
        assertTrue(edited.dihedralP99() < 19, what + ": dihedral p99 over the edited region " + edited.dihedralP99());
        assertEquals(0, edited.foreignKeptFaces(), what + ": faces away from the part are the figure's, exactly");
    }

    @Test
    void aStraightSilhouetteOverASpheresTopGivesACylinderOfTheBasesRadiusEndingWhereItEnds() {
        // The base a circle of radius 0.3 around the top (+z) seen from above; the silhouette its
        // side view, an arm 0.6 wide standing 1.2 out of the base with a round tip.
        double[] sx = {-0.3, -0.3, -0.2, 0, 0.2, 0.3, 0.3}, sy = {0, 1.0, 1.15, 1.2, 1.15, 1.0, 0};
        Extruded e = Extrusion.extrude(SPHERE, circleX(0, 0, 0.3), circleY(0, 0, 0.3), sx, sy, false);
        TriangleMesh m = e.mesh();
        MeshChecker.assertWellFormed(m, "the sphere with an arm");
        double base = Math.sqrt(1 - 0.3 * 0.3);
        assertEquals(base + 1.2, m.bounds()[5], 0.03, "the arm ends 1.2 above the base's rim");
        // Between the joint and the tip, the arm is a cylinder of the base's radius about the z axis.
        int counted = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            if (m.z(v) > base + 0.3 && m.z(v) < base + 0.8) {
                assertEquals(0.3, Math.hypot(m.x(v), m.y(v)), 0.02, "vertex " + v + " at height " + m.z(v));
                counted++;
            }
        }
        assertTrue(counted > 50, counted + " vertices along the arm");
        double cylinder = Math.PI * 0.09 * 1.2;
        assertEquals(MeshQuality.volume(SPHERE) + cylinder, MeshQuality.volume(m), 0.25 * cylinder, "the sphere and about an arm's volume");
    }

    @Test
    void aBaseNearTheOutlineGivesAPartStandingOutAlongTheSurfacesNormalThereSideways() {
        // A base near the sphere's right-hand edge faces right and forward: the part pulled out
        // of it leaves along the sphere's normal there (its position), as an arm out of a side.
        double[] sx = {0.6, 0.6, 0.65, 0.75, 0.85, 0.9, 0.9}, sy = {0, 0.6, 0.75, 0.8, 0.75, 0.6, 0};
        Extruded e = Extrusion.extrude(SPHERE, circleX(0.75, 0, 0.15), circleY(0.75, 0, 0.15), sx, sy, false);
        TriangleMesh m = e.mesh();
        MeshChecker.assertWellFormed(m, "the sphere with an arm out of its side");
        double[] foot = {0.75, 0, Math.sqrt(1 - 0.75 * 0.75)};
        int far = -1;
        double best = 0;
        for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
            double d = Math.sqrt(Math.pow(m.x(v) - foot[0], 2) + Math.pow(m.y(v) - foot[1], 2) + Math.pow(m.z(v) - foot[2], 2));
            if (d > best) {
                best = d;
                far = v;
            }
        }
        double cos = ((m.x(far) - foot[0]) * foot[0] + (m.y(far) - foot[1]) * foot[1] + (m.z(far) - foot[2]) * foot[2]) / best;
        assertTrue(cos > Math.cos(Math.toRadians(10)), "the part's tip lies " + Math.toDegrees(Math.acos(cos)) + " degrees off the normal");
        assertEquals(0.8, best, 0.05, "the tip stands 0.8 out of the surface, as drawn");
        assertTrue(m.bounds()[3] > 1.2, "the part reaches out past the sphere's side: " + m.bounds()[3]);
    }

    @Test
    void anArmBentThroughHalfATurnFollowsItsSilhouetteToItsTip() {
        // Up 0.4 out of a base of radius 0.3, then round an arc of radius 0.6 through 60 to 180
        // degrees, tapering, to a round tip: the tip is where the arm ends, not its farthest point.
        for (int degrees = 60; degrees <= 180; degrees += 60) {
            double[][] arm = bentArm(Math.toRadians(degrees));
            Extruded e = Extrusion.extrude(SPHERE, circleX(0, 0, 0.3), circleY(0, 0, 0.3), arm[0], arm[1], false);
            MeshChecker.assertWellFormed(e.mesh(), "the sphere with an arm bent " + degrees + " degrees");
            // The silhouette's plane stands on the base (x across, y out along +z): the arm's end
            // lies where the silhouette's does, 0.4 + 0.6 sin(angle) up and 0.6 (1 - cos) across.
            double a = Math.toRadians(degrees), endX = -0.6 * (1 - Math.cos(a)), endUp = 0.4 + 0.6 * Math.sin(a);
            TriangleMesh m = e.mesh();
            double nearest = Double.POSITIVE_INFINITY, top = Math.sqrt(1 - 0.09);
            for (int v = m.vertexCount() - e.newVertices(); v < m.vertexCount(); v++) {
                nearest = Math.min(nearest, Math.hypot(Math.hypot(m.x(v) - endX, m.y(v)), m.z(v) - top - endUp));
            }
            assertTrue(nearest < 0.3, degrees + " degrees: the arm passes within " + nearest + " of the silhouette's end");
        }
    }

    /** The silhouette of {@link #anArmBentThroughHalfATurnFollowsItsSilhouetteToItsTip}. */
    private static double[][] bentArm(double turn) {
        int k = 40;
        double length = 0.4 + 0.6 * turn;
        double[] x = new double[2 * (k + 1) + 11], y = new double[x.length];
        double[] end = new double[4];
        for (int i = 0; i <= k; i++) {
            double s = length * i / k, w = 0.3 * (1 - 0.3 * i / k);
            double[] at = s <= 0.4 ? new double[] {0, s, 1, 0}
                    : new double[] {-0.6 + 0.6 * Math.cos((s - 0.4) / 0.6), 0.4 + 0.6 * Math.sin((s - 0.4) / 0.6),
                        Math.cos((s - 0.4) / 0.6), Math.sin((s - 0.4) / 0.6)};
            x[i] = at[0] - w * at[2];
            y[i] = at[1] - w * at[3];
            x[x.length - 1 - i] = at[0] + w * at[2];
            y[y.length - 1 - i] = at[1] + w * at[3];
            end = at;
        }
        double w = 0.21, tx = -end[3], ty = end[2];
        for (int j = 1; j <= 11; j++) {
            double phi = Math.PI * j / 12;
            x[k + j] = end[0] - w * end[2] * Math.cos(phi) + w * tx * Math.sin(phi);
            y[k + j] = end[1] - w * end[3] * Math.cos(phi) + w * ty * Math.sin(phi);
        }
        return new double[][] {x, y};
    }

    @Test
    void aPaintedFigureKeepsItsColoursAndTheNewPartTakesTheBaseLoopsMeanColour() {
        int[] colors = new int[SPHERE.vertexCount()];
        for (int v = 0; v < colors.length; v++) {
            colors[v] = SPHERE.y(v) > 0 ? 0xc04020 : 0x2040c0;
        }
        TriangleMesh painted = SPHERE.withColors(colors);
        double[] sx = {-0.3, 0, 0.3}, sy = {0, 0.8, 0};
        Extruded e = Extrusion.extrude(painted, circleX(0, 0, 0.3), circleY(0, 0, 0.3), sx, sy, false);
        TriangleMesh m = e.mesh();
        assertTrue(m.hasColors());
        int first = m.vertexCount() - e.newVertices(), part = m.color(first);
        for (int v = first; v < m.vertexCount(); v++) {
            assertEquals(part, m.color(v), "the new part is one colour");
        }
        // The base straddles the two colours: the part's colour lies between them, channel by channel.
        for (int shift = 16; shift >= 0; shift -= 8) {
            int k = part >> shift & 0xff, a = 0xc04020 >> shift & 0xff, b = 0x2040c0 >> shift & 0xff;
            assertTrue(a == b ? k == a : k > Math.min(a, b) && k < Math.max(a, b), "colour " + Integer.toHexString(part) + " is a blend of the two");
        }
        int red = 0, blue = 0;
        for (int v = 0; v < first; v++) {
            red += m.color(v) == 0xc04020 ? 1 : 0;
            blue += m.color(v) == 0x2040c0 ? 1 : 0;
        }
        assertTrue(red > 1000 && blue > 1000, red + " red and " + blue + " blue vertices kept");
    }

    @Test
    void aPartThatWouldRunIntoTheFigureOrASilhouetteBentBackOnItselfIsRefused() {
        // A ball and a smaller one over its side: an arm out of the side of the first, along its
        // facing direction (out and up at 37 degrees), would pass through the second.
        TriangleMesh ball = Icosphere.create(4, 1.0), small = Icosphere.create(3, 0.6);
        int n = ball.vertexCount();
        double[] p = java.util.Arrays.copyOf(ball.positions(), ball.positions().length + small.positions().length);
        for (int v = 0; v < small.vertexCount(); v++) {
            p[3 * (n + v)] = small.x(v) + 1.6;
            p[3 * (n + v) + 1] = small.y(v);
            p[3 * (n + v) + 2] = small.z(v) + 2.0;
        }
        int[] t = java.util.Arrays.copyOf(ball.triangles(), ball.triangles().length + small.triangles().length);
        for (int i = 0; i < small.triangles().length; i++) {
            t[ball.triangles().length + i] = small.triangles()[i] + n;
        }
        TriangleMesh two = new TriangleMesh(p, t);
        double[] sx = {0.6, 2.4, 2.6, 2.4, 0.6}, sy = {-0.2, -0.2, 0, 0.2, 0.2};
        InvalidExtrusionException into = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(two, circleX(0.6, 0, 0.2), circleY(0.6, 0, 0.2), sx, sy, false));
        assertTrue(into.getMessage().contains("would run into the figure"), into.getMessage());
        // An arm that turns back over its own base, its inner side folded in a hairpin tighter
        // than the arm is wide: the rings paired across the turn would cross.
        double[] hx = {-0.3, -0.3, 1.2, 1.2, -0.1, -0.1, 0.3}, hy = {0, 1.2, 1.2, 0.8, 0.8, 0.3, 0};
        InvalidExtrusionException folded = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, circleX(0, 0, 0.3), circleY(0, 0, 0.3), hx, hy, false));
        assertTrue(folded.getMessage().contains("bends more sharply than its width"), folded.getMessage());
        for (InvalidExtrusionException x : List.of(into, folded)) {
            assertTrue(!x.getMessage().contains("\n"), "one line: " + x.getMessage());
        }
    }

    @Test
    void aPartThatWouldPassThroughAThinPieceOfTheFigureBetweenItsRingsIsRefused() {
        // A ball and a thin plate over its side, across the way an arm out of the ball's side
        // goes (out and up at 37 degrees, along the base's facing direction): the plate, a
        // fortieth of the rings' spacing thick, lies between two rings of the arm, so no vertex
        // of the arm is inside the figure, yet the arm's faces cross the plate's.
        TriangleMesh ball = Icosphere.create(4, 1.0), plate = Icosphere.create(3, 0.6);
        double dx = 0.6, dz = 0.8, thin = 0.003;
        int n = ball.vertexCount();
        double[] p = java.util.Arrays.copyOf(ball.positions(), ball.positions().length + plate.positions().length);
        for (int v = 0; v < plate.vertexCount(); v++) {
            double along = plate.x(v) * dx + plate.z(v) * dz, squeeze = (thin - 1) * along;
            p[3 * (n + v)] = plate.x(v) + squeeze * dx + 1.2;
            p[3 * (n + v) + 1] = plate.y(v);
            p[3 * (n + v) + 2] = plate.z(v) + squeeze * dz + 1.6;
        }
        int[] t = java.util.Arrays.copyOf(ball.triangles(), ball.triangles().length + plate.triangles().length);
        for (int i = 0; i < plate.triangles().length; i++) {
            t[ball.triangles().length + i] = plate.triangles()[i] + n;
        }
        TriangleMesh two = new TriangleMesh(p, t);
        MeshChecker.assertWellFormed(ball, "the ball");
        double[] sx = {0.6, 2.4, 2.6, 2.4, 0.6}, sy = {-0.2, -0.2, 0, 0.2, 0.2};
        InvalidExtrusionException through = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(two, circleX(0.6, 0, 0.2), circleY(0.6, 0, 0.2), sx, sy, false));
        assertTrue(through.getMessage().contains("would pass through the figure"), through.getMessage());
        assertTrue(!through.getMessage().contains("\n"), "one line: " + through.getMessage());
    }

    @Test
    void aBaseLoopThatMissesTheFigureCrossesItsOutlineOrItselfIsRefusedInOneLine() {
        double[] sx = {-0.2, 0, 0.2}, sy = {0, 1, 0};
        InvalidExtrusionException misses = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, circleX(3, 0, 0.2), circleY(3, 0, 0.2), sx, sy, false));
        assertTrue(misses.getMessage().contains("misses the figure"), misses.getMessage());
        InvalidExtrusionException outline = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, circleX(0.9, 0, 0.3), circleY(0.9, 0, 0.3), sx, sy, false));
        assertTrue(outline.getMessage().contains("crosses the figure's outline"), outline.getMessage());
        // The place named is where the loop crosses the outline (the unit circle, seen along z),
        // not the first point of it found off the figure: a loop 50 times the ball's size leaves
        // it within an edge of its first corner.
        InvalidExtrusionException far = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, new double[] {0, 50, 50, 0}, new double[] {0.5, 0.5, 50, 50}, sx, sy, false));
        for (InvalidExtrusionException e : List.of(outline, far)) {
            java.util.regex.Matcher m = java.util.regex.Pattern.compile("near \\(([-0-9.e+]+), ([-0-9.e+]+)\\)").matcher(e.getMessage());
            assertTrue(m.find(), e.getMessage());
            double r = Math.hypot(Double.parseDouble(m.group(1)), Double.parseDouble(m.group(2)));
            assertEquals(1, r, 0.01, "the place named lies on the outline: " + e.getMessage());
        }
        InvalidExtrusionException itself = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, new double[] {-0.2, 0.2, 0.2, -0.2}, new double[] {-0.2, 0.2, -0.2, 0.2}, sx, sy, false));
        assertTrue(itself.getMessage().contains("crosses itself"), itself.getMessage());
        for (InvalidExtrusionException e : List.of(misses, outline, itself)) {
            assertTrue(!e.getMessage().contains("\n"), "one line: " + e.getMessage());
        }
    }

    @Test
    void aSilhouetteAwayFromTheBaseOrCrossingItselfIsRefusedInOneLine() {
        double[] bx = circleX(0, 0, 0.3), by = circleY(0, 0, 0.3);
        InvalidExtrusionException away = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {0.5, 0.7, 0.9}, new double[] {0, 0.5, 0}, false));
        assertTrue(away.getMessage().contains("must start and end at the base loop"), away.getMessage());
        InvalidExtrusionException crossing = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {-0.3, 0.3, -0.3, 0.3}, new double[] {0, 0.6, 0.6, 0}, false));
        assertTrue(crossing.getMessage().contains("crosses itself"), crossing.getMessage());
        InvalidExtrusionException flat = assertThrows(InvalidExtrusionException.class,
                () -> Extrusion.extrude(SPHERE, bx, by, new double[] {-0.3, 0.3}, new double[] {0, 0}, false));
        assertTrue(flat.getMessage().contains("three distinct points"), flat.getMessage());
        for (InvalidExtrusionException e : List.of(away, crossing, flat)) {
            assertTrue(!e.getMessage().contains("\n"), "one line: " + e.getMessage());
        }
    }

    static double diagonal(TriangleMesh m) {
        double[] b = m.bounds();
        return Math.sqrt(Math.pow(b[3] - b[0], 2) + Math.pow(b[4] - b[1], 2) + Math.pow(b[5] - b[2], 2));
    }

    static double[] circleX(double cx, double cy, double r) {
        double[] x = new double[48];
        for (int i = 0; i < x.length; i++) {
            x[i] = cx + r * Math.cos(2 * Math.PI * i / x.length);
        }
        return x;
    }

    static double[] circleY(double cx, double cy, double r) {
        double[] y = new double[48];
        for (int i = 0; i < y.length; i++) {
            y[i] = cy + r * Math.sin(2 * Math.PI * i / y.length);
        }
        return y;
    }
}
