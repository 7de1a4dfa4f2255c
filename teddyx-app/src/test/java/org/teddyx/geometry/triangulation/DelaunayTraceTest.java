package org.teddyx.geometry.triangulation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.triangulate.DelaunayTriangulationBuilder;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.samples.Samples;

/**
 * The divide-and-conquer trace (thesis Illustrations 5-14) records what the algorithm does, as
 * the thesis describes it, without changing what it makes. Random points in general position, so
 * the Delaunay triangulation is unique and JTS's is an independent oracle; every predicate the
 * trace reports is checked again in plain floating point, far from degeneracy.
 */
class DelaunayTraceTest {
    private static final int SETS = 200;

    @Test
    void tracingGivesTheSameTrianglesAsTheUntracedRun_onEveryConvexPieceOfTheSamples() {
        for (String name : Samples.names()) {
            Stroke s = StrokePreparation.prepare(Samples.stroke(name), 0, true);
            for (int[] piece : Triangulator.stages(s).convexPieces()) {
                IntList plain = new IntList(3 * piece.length);
                new DelaunayDivideAndConquer().triangulate(s.xs(), s.ys(), piece, plain);
                assertArrayEquals(plain.toArray(), Triangulator.delaunayTrace(s, piece).triangles(), name);
            }
        }
    }

    @Test
    void theLastMergeLeavesJtsDelaunayTriangulation() {
        Random rnd = new Random(5);
        for (int k = 0; k < SETS; k++) {
            Stroke s = randomPoints(rnd, 4 + rnd.nextInt(40));
            DelaunayTrace trace = Triangulator.delaunayTrace(s, all(s.size()));
            DelaunayStep last = trace.steps().get(trace.steps().size() - 1);
            DelaunayStep.Merged top = assertInstanceOf(DelaunayStep.Merged.class, last);
            assertEquals(0, top.lo());
            assertEquals(s.size(), top.hi());
            assertEquals(jtsEdges(s), edgeSet(top.edges()), "set " + k);
        }
    }

    @Test
    void subsetsAreHalvesInXThenYOrder_theOddPointLeft_downToTwoOrThreePoints() {
        Random rnd = new Random(6);
        for (int k = 0; k < SETS; k++) {
            Stroke s = randomPoints(rnd, 4 + rnd.nextInt(40));
            DelaunayTrace trace = Triangulator.delaunayTrace(s, all(s.size()));
            int[] sorted = trace.sorted();
            for (int i = 1; i < sorted.length; i++) {
                Point2 a = s.point(sorted[i - 1]), b = s.point(sorted[i]);
                assertTrue(a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()), "sorted by x, then y");
            }
            int covered = 0;
            for (DelaunayStep step : trace.steps()) {
                if (step instanceof DelaunayStep.Divided d) {
                    assertEquals((d.hi() - d.lo() + 1) / 2, d.mid() - d.lo());
                    assertTrue(d.hi() - d.lo() >= 4);
                } else if (step instanceof DelaunayStep.Joined j) {
                    assertTrue(j.hi() - j.lo() == 2 || j.hi() - j.lo() == 3);
                    assertEquals(covered, j.lo(), "leaves in order, without gaps");
                    covered = j.hi();
                }
            }
            assertEquals(s.size(), covered);
        }
    }

    @Test
    void everyMergeStartsAtTheLowestCommonTangent_andItsCandidatesAreJoinedToTheirBasePointAboveTheBaseEdge() {
        Random rnd = new Random(7);
        for (int k = 0; k < SETS; k++) {
            Stroke s = randomPoints(rnd, 4 + rnd.nextInt(40));
            DelaunayTrace trace = Triangulator.delaunayTrace(s, all(s.size()));
            int[] sorted = trace.sorted();
            List<DelaunayStep> steps = trace.steps();
            for (int i = 0; i < steps.size(); i++) {
                if (!(steps.get(i) instanceof DelaunayStep.BaseEdge b)) {
                    continue;
                }
                boolean first = !(steps.get(i - 1) instanceof DelaunayStep.NewBase);
                if (first) {
                    assertTrue(rank(sorted, b.left()) < b.mid() && rank(sorted, b.right()) >= b.mid(), "a left and a right point");
                    for (int r = b.lo(); r < b.hi(); r++) {
                        assertTrue(orient(s, b.left(), b.right(), sorted[r]) >= 0, "no point of the subsets below the base edge");
                    }
                }
                Set<Long> edges = edgeSet(b.edges());
                checkCandidates(s, b, b.leftCandidates(), b.left(), edges, true);
                checkCandidates(s, b, b.rightCandidates(), b.right(), edges, false);
            }
        }
    }

    @Test
    void aCandidateWhoseCircumcircleHoldsTheNextIsDeletedNextAndNoOtherIs() {
        Random rnd = new Random(8);
        int failed = 0;
        for (int k = 0; k < SETS; k++) {
            Stroke s = randomPoints(rnd, 4 + rnd.nextInt(40));
            List<DelaunayStep> steps = Triangulator.delaunayTrace(s, all(s.size())).steps();
            for (int i = 0; i < steps.size(); i++) {
                DelaunayStep step = steps.get(i);
                if (step instanceof DelaunayStep.CircumcircleTest t) {
                    // When the candidates run out, the next one is the other base point, on the circle.
                    boolean onCircle = t.next() == t.left() || t.next() == t.right();
                    assertEquals(!onCircle && inCircle(s, t.left(), t.right(), t.candidate(), t.next()), t.contains(), "the test's answer");
                    if (t.contains()) {
                        failed++;
                        DelaunayStep.EdgeDeleted d = assertInstanceOf(DelaunayStep.EdgeDeleted.class, steps.get(i + 1));
                        int base = t.leftSide() ? t.left() : t.right();
                        assertEquals(Set.of(base, t.candidate()), Set.of(d.from(), d.to()));
                        assertFalse(edgeSet(d.edges()).contains(key(d.from(), d.to())), "the edge is gone");
                    } else {
                        assertFalse(i + 1 < steps.size() && steps.get(i + 1) instanceof DelaunayStep.EdgeDeleted);
                    }
                }
            }
        }
        assertTrue(failed > SETS, "the random sets exercise deletions: " + failed);
    }

    @Test
    void theNewBasePointIsTheLeftCandidateExactlyWhenTheRightCandidatesCircleHoldsIt() {
        Random rnd = new Random(9);
        for (int k = 0; k < SETS; k++) {
            Stroke s = randomPoints(rnd, 4 + rnd.nextInt(40));
            for (DelaunayStep step : Triangulator.delaunayTrace(s, all(s.size())).steps()) {
                if (step instanceof DelaunayStep.NewBase n) {
                    assertTrue(n.leftCandidate() >= 0 || n.rightCandidate() >= 0);
                    boolean left = n.rightCandidate() < 0
                            || (n.leftCandidate() >= 0 && inCircle(s, n.left(), n.right(), n.rightCandidate(), n.leftCandidate()));
                    assertEquals(left, n.tookLeft());
                    long drawn = left ? key(n.leftCandidate(), n.right()) : key(n.left(), n.rightCandidate());
                    assertTrue(edgeSet(n.edges()).contains(drawn), "the new base edge is drawn");
                }
            }
        }
    }

    private static void checkCandidates(Stroke s, DelaunayStep.BaseEdge b, int[] candidates, int base, Set<Long> edges, boolean left) {
        double previous = -1;
        for (int c : candidates) {
            assertTrue(edges.contains(key(base, c)), "a candidate is joined to its base point");
            assertTrue(orient(s, b.left(), b.right(), c) > 0, "a candidate lies above the base edge");
            int other = left ? b.right() : b.left();
            double angle = angle(s.point(base), s.point(other), s.point(c));
            assertTrue(angle > previous, "candidates in the order of their angle with the base edge");
            previous = angle;
        }
    }

    /** The angle at a between the rays to b and to c, in [0, pi]. */
    private static double angle(Point2 a, Point2 b, Point2 c) {
        double ux = b.x() - a.x(), uy = b.y() - a.y(), vx = c.x() - a.x(), vy = c.y() - a.y();
        return Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy);
    }

    private static Stroke randomPoints(Random rnd, int n) {
        // The points need not bound a simple polygon: the trace only reads their coordinates.
        List<Point2> pts = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            pts.add(new Point2(rnd.nextDouble() * 100, rnd.nextDouble() * 100));
        }
        return Stroke.of(pts);
    }

    private static int[] all(int n) {
        int[] ids = new int[n];
        for (int i = 0; i < n; i++) {
            ids[i] = i;
        }
        return ids;
    }

    private static int rank(int[] sorted, int v) {
        for (int i = 0; i < sorted.length; i++) {
            if (sorted[i] == v) {
                return i;
            }
        }
        throw new AssertionError("vertex " + v + " not in the piece");
    }

    private static double orient(Stroke s, int a, int b, int c) {
        Point2 p = s.point(a), q = s.point(b), r = s.point(c);
        return Math.signum((q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x()));
    }

    /** Whether d lies inside the circle through a, b and c, by the circumcentre in plain doubles. */
    private static boolean inCircle(Stroke s, int a, int b, int c, int d) {
        Point2 p = s.point(a), q = s.point(b), r = s.point(c), t = s.point(d);
        double bx = q.x() - p.x(), by = q.y() - p.y(), cx = r.x() - p.x(), cy = r.y() - p.y();
        double den = 2 * (bx * cy - by * cx);
        double ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / den;
        double uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / den;
        return Math.hypot(t.x() - p.x() - ux, t.y() - p.y() - uy) < Math.hypot(ux, uy);
    }

    private static Set<Long> jtsEdges(Stroke s) {
        List<Coordinate> cs = new ArrayList<>();
        for (Point2 p : s.points()) {
            cs.add(new Coordinate(p.x(), p.y()));
        }
        DelaunayTriangulationBuilder builder = new DelaunayTriangulationBuilder();
        builder.setSites(cs);
        Geometry edges = builder.getEdges(new GeometryFactory());
        Set<Long> out = new HashSet<>();
        for (int i = 0; i < edges.getNumGeometries(); i++) {
            Coordinate[] e = edges.getGeometryN(i).getCoordinates();
            out.add(key(index(s, e[0]), index(s, e[1])));
        }
        return out;
    }

    private static int index(Stroke s, Coordinate c) {
        for (int i = 0; i < s.size(); i++) {
            if (s.x(i) == c.x && s.y(i) == c.y) {
                return i;
            }
        }
        throw new AssertionError("JTS made a point " + c);
    }

    private static Set<Long> edgeSet(int[] flat) {
        Set<Long> out = new HashSet<>();
        for (int i = 0; i < flat.length; i += 2) {
            out.add(key(flat[i], flat[i + 1]));
        }
        return out;
    }

    private static long key(int a, int b) {
        return ((long) Math.min(a, b) << 32) | Math.max(a, b);
    }
}
