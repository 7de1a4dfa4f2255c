package org.teddyx.geometry.cutting;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.EditedRegion;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;

class CuttingTest {
    private static final TriangleMesh SPHERE = Icosphere.create(4, 1.0);

    @Test
    void aStraightStrokeThroughTheMiddleOfASphereKeepsAClosedHalfOnItsRight() {
        // Heading up the y axis, the right is +x.
        Cut cut = Cutting.cut(SPHERE, new double[] {0, 0}, new double[] {-0.5, 0.5}, CutSide.RIGHT, false);
        TriangleMesh half = cut.mesh();
        MeshChecker.assertWellFormed(half, "the half sphere");
        assertEquals(1, cut.faces());
        for (int v = 0; v < half.vertexCount(); v++) {
            assertTrue(half.x(v) >= -1e-12, "vertex " + v + " at x = " + half.x(v) + " is left of the stroke");
        }
        double whole = MeshQuality.volume(SPHERE), kept = MeshQuality.volume(half);
        assertEquals(0.5, kept / whole, 0.01, "the half keeps half the volume");
        // The cut face lies in the plane x = 0 and is a disc of the sphere's radius.
        double faceArea = 0;
        int[] t = half.triangles();
        for (int f = 0; f < t.length; f += 3) {
            if (Math.abs(half.x(t[f])) < 1e-12 && Math.abs(half.x(t[f + 1])) < 1e-12 && Math.abs(half.x(t[f + 2])) < 1e-12) {
                faceArea += 0.5 * Math.abs((half.y(t[f + 1]) - half.y(t[f])) * (half.z(t[f + 2]) - half.z(t[f]))
                        - (half.z(t[f + 1]) - half.z(t[f])) * (half.y(t[f + 2]) - half.y(t[f])));
            }
        }
        assertEquals(Math.PI, faceArea, 0.03 * Math.PI, "the cut face is the sphere's great disc");
    }

    @Test
    void theTwoSidesOfOneCutAddUpToTheWholeFigure() {
        Random random = new Random(7);
        List<FigureStrokes.Named> blobs = FigureStrokes.blobs(3, 6);
        for (FigureStrokes.Named blob : blobs) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            double[] b = figure.bounds();
            double[][] stroke = randomStroke(random, b);
            Cut right = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT, false);
            Cut left = Cutting.cut(figure, stroke[0], stroke[1], CutSide.LEFT, false);
            MeshChecker.assertWellFormed(right.mesh(), blob.name() + " right of the cut");
            MeshChecker.assertWellFormed(left.mesh(), blob.name() + " left of the cut");
            double whole = MeshQuality.volume(figure), r = MeshQuality.volume(right.mesh()), l = MeshQuality.volume(left.mesh());
            assertTrue(r < whole && l < whole, blob.name() + ": each side is smaller than the figure");
            // Snapping moves rim vertices by under a fifth of an edge, so the sum is nearly exact.
            assertEquals(whole, r + l, 0.01 * whole, blob.name() + ": the two sides make the whole");
        }
    }

    @Test
    void theRoundedRimMeetsTheFigureQualityBoundsKeepsTheRestExactlyAndTakesLittleVolume() {
        Random random = new Random(11);
        for (FigureStrokes.Named blob : FigureStrokes.blobs(5, 8)) {
            TriangleMesh figure = TeddyPipeline.build(blob.stroke(), -1, true, FigureOptions.DEFAULT).mesh();
            double[][] stroke = randomStroke(random, figure.bounds());
            Cut sharp = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT, false);
            Cut rounded = Cutting.cut(figure, stroke[0], stroke[1], CutSide.RIGHT);
            MeshChecker.assertWellFormed(rounded.mesh(), blob.name() + " cut, rim rounded");
            MeshQuality before = MeshQuality.of(sharp.mesh()), after = MeshQuality.of(rounded.mesh());
            assertTrue(before.dihedralMax() > 75, blob.name() + ": a sharp cut's rim is a crease of " + before.dihedralMax());
            // Measured on these eight: sharp 93-150 degrees; rounded 20-47, dihedral p99 over the
            // edited region 12.5-30.4 (the blobs' own is 12.5-13; 16.3-34.7 with a blend of six rings
            // whatever the crease), smallest-angle p5 42.8-45.8, spread 0.10-0.23, 93.2-98.6 % of the
            // volume; with the band's edges shorter at the rim (0.6 of its length, SeamRemesher.AT_SEAM)
            // the spread is 0.15-0.30, under the figure bound of 0.35. The worst p99 is a small tip cut off, its rim a sharp crease nearly all round,
            // where the blend's volume budget narrows the fillet.
            assertTrue(after.dihedralMax() < 60, blob.name() + ": the rim's crease of " + before.dihedralMax()
                    + " degrees is rounded to " + after.dihedralMax() + ", over the bound of 60");
            EditedRegion edited = EditedRegion.of(figure, rounded.mesh());
            assertTrue(edited.dihedralP99() < 31, blob.name() + ": dihedral p99 over the edited region " + edited.dihedralP99());
            assertTrue(after.dihedralP99() < 35, blob.name() + ": dihedral p99 " + after.dihedralP99());
            assertTrue(after.minAngleP5() > 40, blob.name() + ": smallest-angle p5 " + after.minAngleP5());
            assertTrue(after.edgeSpread() < 0.35, blob.name() + ": edge-length spread " + after.edgeSpread());
            assertEquals(0, edited.foreignKeptFaces(), blob.name() + ": faces away from the rim are the figure's, exactly");
            double v = MeshQuality.volume(sharp.mesh());
            assertTrue(MeshQuality.volume(rounded.mesh()) > 0.92 * v, blob.name() + ": rounding takes little volume");
        }
    }

    @Test
    void aPaintedFigureKeepsItsColoursAndTheCutFaceTakesItsRimsColour() {
        int[] colors = new int[SPHERE.vertexCount()];
        for (int v = 0; v < colors.length; v++) {
            colors[v] = SPHERE.y(v) > 0 ? 0xc04020 : 0x2040c0;
        }
        TriangleMesh painted = SPHERE.withColors(colors);
        TriangleMesh half = Cutting.cut(painted, new double[] {0.2, 0.2}, new double[] {-0.5, 0.5}, CutSide.RIGHT).mesh();
        assertTrue(half.hasColors());
        int red = 0, blue = 0, between = 0;
        for (int v = 0; v < half.vertexCount(); v++) {
            int c = half.color(v);
            if (c == 0xc04020) {
                red++;
            } else if (c == 0x2040c0) {
                blue++;
            } else {
                between++;
                for (int shift = 16; shift >= 0; shift -= 8) {
                    int k = c >> shift & 0xff, a = 0xc04020 >> shift & 0xff, b = 0x2040c0 >> shift & 0xff;
                    assertTrue(k >= Math.min(a, b) && k <= Math.max(a, b), "colour " + Integer.toHexString(c) + " is a blend of the two");
                }
            }
        }
        assertTrue(red > 100 && blue > 100 && between > 0, red + " red, " + blue + " blue, " + between + " between");
    }

    @Test
    void aBentStrokeAcrossTwoArmsClosesEachWithItsOwnFace() {
        // A U-shaped figure, cut across both arms by one straight stroke.
        TriangleMesh u = TeddyPipeline.build(uShape(), -1, true, FigureOptions.DEFAULT).mesh();
        double[] b = u.bounds();
        // The figure keeps the stroke's x but turns y over (the sketchpad's y runs down): the arms
        // run to low y. Heading -x, the left is low y: the stroke keeps the base and the arms' roots.
        double y = b[1] + 0.2 * (b[4] - b[1]);
        Cut cut = Cutting.cut(u, new double[] {b[3] + 1, b[0] - 1}, new double[] {y, y}, CutSide.RIGHT);
        MeshChecker.assertWellFormed(cut.mesh(), "the U without its arms' tips");
        assertEquals(2, cut.faces(), "one face per arm");
    }

    @Test
    void aCutFaceWhoseRoundedRimWouldCrossTheFigureIsLeftSharpAloneTheOthersRounded() {
        // A stroke just off the slanted end of a U's arm and across its other arm keeps a sliver
        // of the slant's sharp corner, a wedge whose blend crosses itself even within two edges,
        // and the other arm's end, which rounds well.
        TriangleMesh u = slantedU();
        Cut rounded = cutOffCorner(u, 5, 50, true), sharp = cutOffCorner(u, 5, 50, false);
        assertEquals(2, rounded.faces(), "the sliver's face and the arm's");
        assertEquals(1, rounded.roundedFaces(), "the arm's rim rounded, the sliver's left sharp");
        assertTrue(!rounded.rounded() && rounded.sharpNote().contains("1 of 2"), rounded.sharpNote());
        requireClosedPieces(rounded.mesh(), "the U's two ends, one rim rounded");
        double p99 = MeshQuality.of(rounded.mesh()).dihedralP99(), sharpP99 = MeshQuality.of(sharp.mesh()).dihedralP99();
        assertTrue(p99 < 0.5 * sharpP99, "the arm's rounded rim is smoother than both sharp: dihedral p99 " + p99 + " against " + sharpP99);
    }

    @Test
    void aRimWhoseFullBandWouldCrossTheFigureIsRoundedWithinANarrowerOne() {
        // The same U cut a little further from the corner and more steeply: the sliver's rim
        // crosses itself rounded over the full band but not over a narrower one, and both rims
        // are rounded, the figure folding by less than the bound of 60 degrees where the sharp
        // sliver's wedge folds by over 150.
        TriangleMesh u = slantedU();
        Cut rounded = cutOffCorner(u, 8, 55, true), sharp = cutOffCorner(u, 8, 55, false);
        assertEquals(2, rounded.faces());
        assertEquals(2, rounded.roundedFaces(), rounded.sharpNote());
        requireClosedPieces(rounded.mesh(), "the U's two ends, both rims rounded");
        double max = MeshQuality.of(rounded.mesh()).dihedralMax(), sharpMax = MeshQuality.of(sharp.mesh()).dihedralMax();
        assertTrue(max < 60 && sharpMax > 150, "largest dihedral angle " + max + ", sharp " + sharpMax);
    }

    @Test
    void aRimThatFoldsPastTheBoundOverTheFullBandIsRoundedWithinANarrowerOne() {
        // The U's slanted end cut along the slant, a little in from it: the strip of the arm
        // the cut leaves is a wedge the full band folds by 90 degrees, crossing nothing; a
        // narrower band rounds it under the bound, its triangles still well shaped.
        Cut rounded = cutOffCorner(slantedU(), 3, 45, true);
        assertEquals(1, rounded.faces());
        assertTrue(rounded.rounded());
        MeshChecker.assertWellFormed(rounded.mesh(), "the U cut along its slant");
        MeshQuality q = MeshQuality.of(rounded.mesh());
        assertTrue(q.dihedralMax() < 60 && q.minAngleP5() >= 25, "largest dihedral angle " + q.dihedralMax() + ", smallest-angle p5 "
                + q.minAngleP5());
    }

    /** A U whose left arm ends in a slant, its outer corner sharp, sampled every 2 units as a pen would. */
    private static TriangleMesh slantedU() {
        double[] x = {0, 100, 100, 70, 70, 30, 30, 0};
        double[] y = {0, 0, 100, 100, 40, 40, 70, 100};
        List<org.teddyx.geometry.Point2> points = new java.util.ArrayList<>();
        for (int i = 0; i < x.length; i++) {
            int j = (i + 1) % x.length;
            int steps = (int) Math.ceil(Math.hypot(x[j] - x[i], y[j] - y[i]) / 2);
            for (int k = 0; k < steps; k++) {
                points.add(new org.teddyx.geometry.Point2(x[i] + (x[j] - x[i]) * k / steps, y[i] + (y[j] - y[i]) * k / steps));
            }
        }
        return TeddyPipeline.build(org.teddyx.geometry.stroke.Stroke.of(points), FigureOptions.DEFAULT).mesh();
    }

    /**
     * The U cut by a straight stroke through the point {@code in} from the sharp corner along its
     * bisector (the figure turns y over: the corner is at (0, -100)), at {@code degrees} to the
     * x axis, keeping its right.
     */
    private static Cut cutOffCorner(TriangleMesh u, double in, double degrees, boolean rounded) {
        double cx = in * 0.92, cy = -100 + in * 0.38, a = Math.toRadians(degrees);
        double[] sx = {cx - 300 * Math.cos(a), cx + 300 * Math.cos(a)}, sy = {cy - 300 * Math.sin(a), cy + 300 * Math.sin(a)};
        return Cutting.cut(u, sx, sy, CutSide.RIGHT, rounded);
    }

    /** Two closed pieces, each a sphere, crossing nothing: all the checker's tests but the one piece. */
    private static void requireClosedPieces(TriangleMesh m, String what) {
        List<String> problems = MeshChecker.problems(m).stream()
                .filter(p -> !p.contains("connected components") && !p.contains("Euler characteristic")).toList();
        assertTrue(problems.isEmpty(), what + ": " + problems);
        assertTrue(!org.teddyx.mesh.SelfIntersections.any(m), what + " crosses itself nowhere");
    }

    @Test
    void theCutFacesTrianglesAreWellShaped() {
        Cut cut = Cutting.cut(SPHERE, new double[] {-2, 0.1, 2}, new double[] {0.2, -0.1, 0.3}, CutSide.LEFT, false);
        TriangleMesh mesh = cut.mesh();
        double[] angles = MeshQuality.minimumAngles(mesh);
        int faceStart = mesh.triangleCount() - cut.faceTriangles();
        double smallest = 180;
        for (int t = faceStart; t < mesh.triangleCount(); t++) {
            smallest = Math.min(smallest, angles[t]);
        }
        double[] face = Arrays.copyOfRange(angles, faceStart, mesh.triangleCount());
        Arrays.sort(face);
        // An even lattice inside; the smallest angles are where the rim's points, the clipped
        // edges' crossings, lie unevenly.
        assertTrue(face[face.length / 20] > 30, "the cut face's smallest-angle p5 is " + face[face.length / 20]);
        assertTrue(smallest > 8, "the cut face's smallest angle is " + smallest);
        double rimSmallest = 180;
        for (int t = 0; t < faceStart; t++) {
            rimSmallest = Math.min(rimSmallest, angles[t]);
        }
        assertTrue(rimSmallest > 5, "no sliver where the figure was clipped: smallest angle " + rimSmallest);
    }

    @Test
    void aStrokeBesideTheFigureOrCrossingItselfIsRefusedWithOneLine() {
        InvalidCutException beside = assertThrows(InvalidCutException.class,
                () -> Cutting.cut(SPHERE, new double[] {2, 2}, new double[] {-1, 1}, CutSide.LEFT));
        assertTrue(beside.getMessage().contains("does not cut the figure"), beside.getMessage());
        InvalidCutException nothing = assertThrows(InvalidCutException.class,
                () -> Cutting.cut(SPHERE, new double[] {2, 2}, new double[] {-1, 1}, CutSide.RIGHT));
        assertTrue(nothing.getMessage().contains("leaves nothing"), nothing.getMessage());
        InvalidCutException crossing = assertThrows(InvalidCutException.class,
                () -> Cutting.cut(SPHERE, new double[] {-1, 1, 1, 0}, new double[] {0, 0, 0.5, -0.5}, CutSide.RIGHT));
        assertTrue(crossing.getMessage().contains("crosses itself"), crossing.getMessage());
        InvalidCutException one = assertThrows(InvalidCutException.class,
                () -> Cutting.cut(SPHERE, new double[] {0.1, 0.1}, new double[] {0.2, 0.2}, CutSide.RIGHT));
        assertTrue(one.getMessage().contains("two distinct points"), one.getMessage());
        InvalidCutException nan = assertThrows(InvalidCutException.class,
                () -> Cutting.cut(SPHERE, new double[] {0, Double.NaN}, new double[] {0, 1}, CutSide.RIGHT));
        assertTrue(nan.getMessage().contains("point 2"), nan.getMessage());
        for (InvalidCutException e : List.of(beside, nothing, crossing, one, nan)) {
            assertTrue(!e.getMessage().contains("\n"), "one line: " + e.getMessage());
        }
    }

    @Test
    void theSideOfAPointIsExactOnTheStrokeAndBesideIt() {
        CuttingFence fence = CuttingFence.of(new double[] {0, 1, 2}, new double[] {0, 1, 0}, new double[] {-1, -1, 3, 2});
        assertEquals(0, fence.side(0.5, 0.5));
        assertEquals(0, fence.side(-3, -3), "the carried-on start is part of the fence");
        assertEquals(1, fence.side(1, 0.5), "below the roof is right of its direction");
        assertEquals(-1, fence.side(1, 1.5));
        assertEquals(-1, fence.side(Math.nextDown(0.5), Math.nextUp(0.5)));
        assertEquals(1, fence.side(Math.nextUp(0.5), Math.nextDown(0.5)));
    }

    /** A stroke from outside the box to outside it across the figure, with a bend inside. */
    static double[][] randomStroke(Random random, double[] b) {
        double cx = 0.5 * (b[0] + b[3]), cy = 0.5 * (b[1] + b[4]), w = b[3] - b[0], h = b[4] - b[1];
        double angle = random.nextDouble() * Math.PI;
        double ox = cx + (random.nextDouble() - 0.5) * 0.3 * w, oy = cy + (random.nextDouble() - 0.5) * 0.3 * h;
        double dx = Math.cos(angle), dy = Math.sin(angle), reach = w + h;
        double bend = (random.nextDouble() - 0.5) * 0.2 * (w + h);
        return new double[][] {{ox - dx * reach, ox - dy * bend, ox + dx * reach}, {oy - dy * reach, oy + dx * bend, oy + dy * reach}};
    }

    private static org.teddyx.geometry.stroke.Stroke uShape() {
        double[] x = {0, 100, 100, 70, 70, 30, 30, 0};
        double[] y = {0, 0, 150, 150, 50, 50, 150, 150};
        return org.teddyx.geometry.stroke.Stroke.of(x, y, null);
    }
}
