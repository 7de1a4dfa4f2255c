package org.teddyx.geometry.poisson;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.FigureStrokes;
import org.teddyx.testing.MeshChecker;
import org.teddyx.testing.SharedCorpus;

/** The Poisson inflation: its domain, its solve against the disc's exact solution, and its figures. */
class PoissonInflationTest {
    @Test
    void aCircleInflatesToASphere_withinHalfAPercent() {
        double r = 100;
        Stroke circle = FigureStrokes.circle(120, r);
        TriangleMesh m = PoissonInflation.inflate(StrokePreparation.prepare(circle, -1, true), 1);
        MeshChecker.assertWellFormed(m, "circle");
        double worst = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            double d = Math.sqrt(m.x(v) * m.x(v) + m.y(v) * m.y(v) + m.z(v) * m.z(v));
            worst = Math.max(worst, Math.abs(d - r) / r);
        }
        assertTrue(worst < 0.005, "max radial error " + worst);
    }

    @Test
    void theSolveMatchesTheDiscsExactSolution_andConvergesAsTheMeshIsRefined() {
        double r = 1;
        Stroke disc = FigureStrokes.circle(400, r);
        double previous = Double.POSITIVE_INFINITY;
        for (double h : new double[] {0.2, 0.1, 0.05}) {
            PoissonDomain d = PoissonDomain.of(disc, h);
            double[] f = PoissonSolver.solve(d.triangulation(), d.boundaryPoints(), 4);
            double worst = 0;
            List<Point2> pts = d.triangulation().points();
            for (int i = d.boundaryPoints(); i < pts.size(); i++) {
                Point2 p = pts.get(i);
                worst = Math.max(worst, Math.abs(f[i] - (r * r - p.x() * p.x() - p.y() * p.y())));
            }
            assertTrue(worst < 0.02, "h " + h + ": max error " + worst);
            assertTrue(worst < previous, "the error shrinks with the spacing: " + worst + " after " + previous);
            previous = worst;
        }
    }

    @Test
    void theDomainIsATriangulationOfTheStroke_withNoInnerEdgeBetweenTwoStrokePoints() {
        for (FigureStrokes.Named s : strokes()) {
            Stroke polygon;
            try {
                polygon = StrokePreparation.prepare(s.stroke(), -1, true);
            } catch (InvalidStrokeException e) {
                continue;
            }
            PoissonDomain d = PoissonDomain.of(polygon, PoissonInflation.spacing(polygon));
            Triangulation t = d.triangulation();
            int m = d.boundaryPoints();
            double area = 0;
            for (Triangle tri : t.triangles()) {
                for (int i = 0; i < 3; i++) {
                    int u = tri.corner(i), v = tri.corner((i + 1) % 3);
                    boolean strokeEdge = v == (u + 1) % m || u == (v + 1) % m;
                    assertTrue(u >= m || v >= m || strokeEdge, s.name() + ": chord " + u + "-" + v);
                }
                Point2 a = t.points().get(tri.a()), b = t.points().get(tri.b()), c = t.points().get(tri.c());
                assertTrue(Predicates.orient2d(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()) > 0, s.name());
                area += PoissonSolver.area(a, b, c);
            }
            assertEquals(Math.abs(signedArea(t.points().subList(0, m))), area, 1e-9 * area, s.name() + ": the triangles cover the stroke");
        }
    }

    @Test
    void everyFigureIsClosedManifoldOutwardAndFreeOfSelfIntersections_onSamplesTestStrokesCorpusAndBlobs() {
        for (FigureStrokes.Named s : strokes()) {
            Stroke polygon;
            try {
                polygon = StrokePreparation.prepare(s.stroke(), -1, true);
            } catch (InvalidStrokeException e) {
                continue;  // a stroke the pipeline refuses is refused before any inflation
            }
            TriangleMesh m = PoissonInflation.inflate(polygon, 1);
            MeshChecker.assertWellFormed(m, s.family() + " " + s.name());
            assertTrue(m.triangleCount() <= 15_000, s.name() + ": " + m.triangleCount() + " triangles");
        }
    }

    @Test
    void theElevationScalesTheHeightsAndNothingElse() {
        Stroke polygon = StrokePreparation.prepare(FigureStrokes.blobs(3, 1).get(0).stroke(), -1, true);
        TriangleMesh one = PoissonInflation.inflate(polygon, 1), two = PoissonInflation.inflate(polygon, 2);
        assertEquals(one.vertexCount(), two.vertexCount());
        for (int v = 0; v < one.vertexCount(); v++) {
            assertEquals(one.x(v), two.x(v));
            assertEquals(one.y(v), two.y(v));
            assertEquals(2 * one.z(v), two.z(v), 1e-9 * Math.abs(one.z(v)) + 1e-12);
        }
    }

    @Test
    void theFlatFiguresRimGivesTheStrokesFigure_inTheFlatFiguresFrame() {
        for (FigureStrokes.Named s : FigureStrokes.samples()) {
            Stroke polygon = StrokePreparation.prepare(s.stroke(), -1, true);
            // The flat figure is the polygon turned y up: its rim inflates as the turned polygon does.
            double[] up = polygon.ys();
            for (int i = 0; i < up.length; i++) {
                up[i] = -up[i];
            }
            TriangleMesh fromStroke = PoissonInflation.inflate(Stroke.of(polygon.xs(), up, null), 1);
            TriangleMesh fromFlat = PoissonInflation.inflate(org.teddyx.geometry.pipeline.TeddyPipeline.flat(polygon), 1);
            MeshChecker.assertWellFormed(fromFlat, s.name());
            double a = org.teddyx.mesh.MeshQuality.volume(fromStroke), b = org.teddyx.mesh.MeshQuality.volume(fromFlat);
            assertEquals(a, b, 0.01 * a, s.name() + ": the same figure (the lattice rows may fall differently)");
            double[] ba = fromStroke.bounds(), bb = fromFlat.bounds();
            for (int k = 0; k < 6; k++) {
                assertEquals(ba[k], bb[k], 0.01 * (ba[3] - ba[0]), s.name() + ": bounds " + k);
            }
        }
    }

    private static List<FigureStrokes.Named> strokes() {
        List<FigureStrokes.Named> all = new ArrayList<>(FigureStrokes.samples());
        try {
            all.addAll(FigureStrokes.testStrokes());
            SharedCorpus.find("polygons").ifPresent(dir -> {
                try {
                    all.addAll(FigureStrokes.corpus(dir.getParent().getParent(), 3000));
                } catch (IOException e) {
                    throw new IllegalStateException(e);
                }
            });
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        all.addAll(FigureStrokes.blobs(17, 20));
        return all;
    }

    private static double signedArea(List<Point2> p) {
        double twice = 0;
        for (int i = 0; i < p.size(); i++) {
            Point2 a = p.get(i), b = p.get((i + 1) % p.size());
            twice += a.x() * b.y() - b.x() * a.y();
        }
        return twice / 2;
    }
}
