package org.teddyx.geometry.inflation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.MeshChecker;

class InflationTest {
    private static final InflationOptions[] VARIANTS = {
        InflationOptions.DEFAULT,
        InflationOptions.DEFAULT.withRoundness(0),
        InflationOptions.DEFAULT.withRoundness(1).withSmoothing(Smoothing.NONE),
        InflationOptions.DEFAULT.withMode(ElevationMode.TEDDY).withRoundness(7),
        InflationOptions.DEFAULT.withElevation(4).withIterations(20),
    };

    static List<PlanarFigure> handMadeFigures() {
        List<PlanarFigure> figures = new ArrayList<>();
        figures.add(FigureBuilder.regularPolygon(3, 1));
        figures.add(FigureBuilder.regularPolygon(40, 2.5));
        figures.add(FigureBuilder.straightSleeve(10, 1, 20, 5));
        figures.add(FigureBuilder.straightSleeve(3, 1, 1, 0));
        figures.add(FigureBuilder.bentSleeve(0.3, constant(30, 0.4), 4, 3));
        figures.add(FigureBuilder.threeArms(1, 0.25, new int[] {8, 3, 1}, 4));
        return figures;
    }

    @Test
    void everyHandMadeFigureInflatesToAClosedGenusZeroOutwardMeshWithoutSelfIntersections() {
        for (PlanarFigure figure : handMadeFigures()) {
            for (InflationOptions options : VARIANTS) {
                TriangleMesh mesh = Inflation.inflate(figure, options).mesh();
                MeshChecker.assertWellFormed(mesh, figure + " with " + options);
            }
        }
    }

    @Test
    void randomStarShapedFansAndBentSleevesInflateToWellFormedMeshes() {
        Random random = new Random(20240601);
        for (int round = 0; round < 40; round++) {
            PlanarFigure figure = round % 2 == 0 ? randomFan(random) : randomSleeve(random);
            InflationOptions options = InflationOptions.DEFAULT
                    .withElevation(0.5 + 3.5 * random.nextDouble())
                    .withMode(random.nextBoolean() ? ElevationMode.THESIS : ElevationMode.TEDDY)
                    .withRoundness(random.nextInt(6))
                    .withSmoothing(random.nextBoolean() ? Smoothing.NONE : Smoothing.BSPLINE)
                    .withIterations(1 + random.nextInt(8));
            MeshChecker.assertWellFormed(Inflation.inflate(figure, options).mesh(), "round " + round + " " + figure + " " + options);
        }
    }

    @Test
    void vertexAndFaceCountsFollowFromTheFlatFigure() {
        for (PlanarFigure figure : handMadeFigures()) {
            for (int r : new int[] {0, 1, 4}) {
                int boundary = 0, chordal = 0, arcs = 0, faces = 0;
                for (int p = 0; p < figure.pointCount(); p++) {
                    if (figure.isChordal(p)) {
                        chordal++;
                    } else {
                        boundary++;
                    }
                }
                java.util.Set<Long> edges = new java.util.HashSet<>();
                for (int t = 0; t < figure.triangleCount(); t++) {
                    int chordalCorners = 0;
                    for (int c = 0; c < 3; c++) {
                        int a = figure.corner(t, c), b = figure.corner(t, (c + 1) % 3);
                        chordalCorners += figure.isChordal(a) ? 1 : 0;
                        if (figure.isChordal(a) != figure.isChordal(b) && edges.add(((long) Math.min(a, b) << 32) | Math.max(a, b))) {
                            arcs++;
                        }
                    }
                    // Upper and lower: r + 1 arc pieces per side give 2r + 1 faces unless all three are chordal.
                    faces += chordalCorners == 3 ? 2 : 2 * (2 * r + 1);
                }
                TriangleMesh mesh = Inflation.inflate(figure, InflationOptions.DEFAULT.withRoundness(r)).mesh();
                assertEquals(boundary + 2 * chordal + 2 * r * arcs, mesh.vertexCount(), figure + " roundness " + r);
                assertEquals(faces, mesh.triangleCount(), figure + " roundness " + r);
            }
        }
    }

    @Test
    void anInflatedCircleIsASphereInBothModes() {
        // A circle fanned about its centre: every spoke has the radius's length, so both modes
        // raise the centre by the radius, and each arc is a quarter of a great circle.
        double radius = 2.5;
        PlanarFigure circle = FigureBuilder.regularPolygon(48, radius);
        for (ElevationMode mode : ElevationMode.values()) {
            TriangleMesh mesh = Inflation.inflate(circle, InflationOptions.DEFAULT.withMode(mode).withRoundness(6)).mesh();
            for (int v = 0; v < mesh.vertexCount(); v++) {
                double d = Math.sqrt(mesh.x(v) * mesh.x(v) + mesh.y(v) * mesh.y(v) + mesh.z(v) * mesh.z(v));
                assertEquals(radius, d, 1e-9 * radius, mode + " vertex " + v);
            }
        }
    }

    @Test
    void theUpperSurfaceIsAHeightFieldOverTheFlatFigureAndTheLowerItsMirror() {
        PlanarFigure figure = FigureBuilder.threeArms(1, 0.25, new int[] {5, 4, 3}, 3);
        TriangleMesh mesh = Inflation.inflate(figure, InflationOptions.DEFAULT.withRoundness(3)).mesh();
        double[] n = new double[3];
        int up = 0, down = 0;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            mesh.faceNormal(t, n);
            assertTrue(n[2] != 0, "no vertical face: face " + t);
            if (n[2] > 0) {
                up++;
                for (int c = 0; c < 3; c++) {
                    assertTrue(mesh.z(mesh.corner(t, c)) >= 0, "an upward face dips below the plane: face " + t);
                }
            } else {
                down++;
            }
        }
        assertEquals(up, down);
        assertEquals(mesh.triangleCount(), up + down);
    }

    @Test
    void heightsFollowTheirModeDefinitions() {
        PlanarFigure sleeve = FigureBuilder.straightSleeve(4, 1, 4, 2);
        double[] thesis = Elevation.heights(sleeve, ElevationMode.THESIS, 2);
        double[] teddy = Elevation.heights(sleeve, ElevationMode.TEDDY, 1);
        for (int p = 0; p < sleeve.pointCount(); p++) {
            double all = 0, toBoundary = 0;
            int nAll = 0, nBoundary = 0;
            java.util.Set<Integer> neighbours = new java.util.HashSet<>();
            for (int t = 0; t < sleeve.triangleCount(); t++) {
                for (int c = 0; c < 3; c++) {
                    if (sleeve.corner(t, c) == p) {
                        neighbours.add(sleeve.corner(t, (c + 1) % 3));
                        neighbours.add(sleeve.corner(t, (c + 2) % 3));
                    }
                }
            }
            for (int q : neighbours) {
                double d = Math.hypot(sleeve.x(p) - sleeve.x(q), sleeve.y(p) - sleeve.y(q));
                all += d;
                nAll++;
                if (!sleeve.isChordal(q)) {
                    toBoundary += d;
                    nBoundary++;
                }
            }
            if (sleeve.isChordal(p)) {
                assertEquals(2 * all / nAll, thesis[p], 1e-12, "thesis height of " + p);
                assertEquals(toBoundary / nBoundary, teddy[p], 1e-12, "teddy height of " + p);
            } else {
                assertEquals(0, thesis[p]);
                assertEquals(0, teddy[p]);
            }
        }
    }

    @Test
    void humpsGrowWithTheElevationFactorAndTheBSplinesRemoveMostOfThem() {
        // The thesis's finding (Illustration 20) and its cure (Illustrations 21-26), as numbers.
        PlanarFigure sleeve = FigureBuilder.straightSleeve(12, 1, 24, 4);
        double previous = 0;
        for (int factor = 1; factor <= 4; factor++) {
            InflationOptions options = InflationOptions.DEFAULT.withElevation(factor);
            InflatedFigure raw = Inflation.inflate(sleeve, options.withSmoothing(Smoothing.NONE));
            InflatedFigure smoothed = Inflation.inflate(sleeve, options);
            assertTrue(raw.roughness() > previous, "roughness grows with the factor: " + raw.roughness() + " after " + previous);
            assertTrue(smoothed.roughness() < 0.5 * raw.roughness(),
                    "smoothing removes most of it at factor " + factor + ": " + smoothed.roughness() + " of " + raw.roughness());
            assertTrue(smoothed.sleeveRoughness() < 0.2 * raw.sleeveRoughness(), "along the sleeve at factor " + factor
                    + ": " + smoothed.sleeveRoughness() + " of " + raw.sleeveRoughness());
            previous = raw.roughness();
        }
    }

    @Test
    void smoothingKeepsTheFiguresReach() {
        PlanarFigure sleeve = FigureBuilder.bentSleeve(0.25, constant(40, 0.5), Double.POSITIVE_INFINITY, 4);
        double[] before = Inflation.inflate(sleeve, InflationOptions.DEFAULT.withSmoothing(Smoothing.NONE)).mesh().bounds();
        double[] after = Inflation.inflate(sleeve, InflationOptions.DEFAULT.withIterations(50)).mesh().bounds();
        assertEquals(before[0], after[0], 1e-12);
        assertEquals(before[3], after[3], 1e-12);
    }

    @Test
    void malformedFlatFiguresAreRejectedSayingWhere() {
        double[] square = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
        boolean[] chordal = {false, false, false, false, true};
        int[] fan = {4, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0};
        new PlanarFigure(square, chordal, fan, new int[0]);
        assertMessage(() -> new PlanarFigure(square, chordal, new int[] {4, 1, 0, 4, 1, 2, 4, 2, 3, 4, 3, 0}, new int[0]),
                "triangle 0 (0.5, 0.5) (1.0, 0.0) (0.0, 0.0) is not counter-clockwise");
        assertMessage(() -> new PlanarFigure(square, chordal, new int[] {0, 1, 2, 0, 2, 4, 2, 3, 4, 3, 0, 4}, new int[0]),
                "has no chordal point");
        assertMessage(() -> new PlanarFigure(square, chordal, new int[] {4, 0, 1, 4, 1, 2, 4, 2, 3}, new int[0]),
                "rim edge");
        assertMessage(() -> new PlanarFigure(new double[] {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 0.5, 0.2}, new boolean[] {false, false, false, false, true, false},
                fan, new int[0]), "boundary point 5 (0.5, 0.2) is in no triangle");
        assertMessage(() -> new PlanarFigure(square, chordal, fan, new int[] {4, 0}), "axis edge 0 (4, 0) does not join two chordal points");
    }

    private static void assertMessage(Runnable r, String expected) {
        try {
            r.run();
        } catch (IllegalArgumentException e) {
            assertTrue(e.getMessage().contains(expected), "message '" + e.getMessage() + "' lacks '" + expected + "'");
            return;
        }
        throw new AssertionError("no error; expected " + expected);
    }

    static double[] constant(int n, double v) {
        double[] a = new double[n];
        java.util.Arrays.fill(a, v);
        return a;
    }

    private static PlanarFigure randomFan(Random random) {
        int n = 3 + random.nextInt(60);
        double[] outline = new double[2 * n];
        double[] angles = new double[n];
        for (int i = 0; i < n; i++) {
            angles[i] = random.nextDouble() * 2 * Math.PI;
        }
        java.util.Arrays.sort(angles);
        for (int i = 0; i < n; i++) {
            angles[i] = 2 * Math.PI * i / n + (angles[i] - Math.PI) * 0.3 / n; // jittered, still increasing
            double r = 0.5 + random.nextDouble() * 2;
            outline[2 * i] = r * Math.cos(angles[i]);
            outline[2 * i + 1] = r * Math.sin(angles[i]);
        }
        return FigureBuilder.fan(outline, 0, 0);
    }

    private static PlanarFigure randomSleeve(Random random) {
        int n = 2 + random.nextInt(40);
        double spacing = 0.1 + random.nextDouble() * 0.3;
        double[] halfWidth = new double[n + 1];
        double w = 0.3 + random.nextDouble() * 0.5;
        for (int i = 0; i <= n; i++) {
            w = Math.max(0.1, Math.min(1.0, w + (random.nextDouble() - 0.5) * 0.1));
            halfWidth[i] = w;
        }
        double bend = random.nextBoolean() ? Double.POSITIVE_INFINITY : (random.nextBoolean() ? 1 : -1) * (2.5 + random.nextDouble() * 10);
        return FigureBuilder.bentSleeve(spacing, halfWidth, bend, random.nextInt(6));
    }
}
