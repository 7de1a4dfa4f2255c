package org.teddyx.figures;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.DelaunayStep;
import org.teddyx.geometry.triangulation.DelaunayTrace;
import org.teddyx.geometry.triangulation.Triangulator;

/**
 * The thesis's Illustrations 5-14 (Section II): the divide-and-conquer Delaunay triangulation of
 * the largest convex piece of a stroke, step by step, drawn from the trace the triangulator
 * records of its own run ({@link Triangulator#delaunayTrace}). The merge shown is the last and
 * largest one, that of the two halves of the piece; where it has no step of a kind (a small piece
 * whose every candidate edge is Delaunay), the picture says so and shows the nearest there is.
 */
public final class DelaunayIllustrations {
    private static final Color LEFT = new Color(30, 90, 200);
    private static final Color RIGHT = new Color(220, 120, 20);
    private static final Color BASE = new Color(20, 150, 60);
    private static final Color TEST = new Color(200, 40, 40);
    private static final Color EDGE = new Color(90, 90, 100);

    private final Stroke polygon;
    private final int[] piece;
    private final DelaunayTrace trace;
    private final int[] sorted;
    private final List<Point2> piecePoints = new ArrayList<>();
    private final int pieces;
    /** The steps of the last merge: from its first base edge up to and including its Merged step. */
    private final List<DelaunayStep> topMerge;
    private final DelaunayStep.Merged top;

    private DelaunayIllustrations(Stroke polygon) {
        this.polygon = polygon;
        List<int[]> all = Triangulator.stages(polygon).convexPieces();
        int[] largest = all.get(0);
        for (int[] p : all) {
            if (p.length > largest.length) {
                largest = p;
            }
        }
        this.piece = largest;
        this.pieces = all.size();
        this.trace = Triangulator.delaunayTrace(polygon, piece);
        this.sorted = trace.sorted();
        for (int v : piece) {
            piecePoints.add(polygon.point(v));
        }
        List<DelaunayStep> steps = trace.steps();
        int end = steps.size() - 1;
        while (end >= 0 && !(steps.get(end) instanceof DelaunayStep.Merged)) {
            end--;
        }
        if (end < 0) {
            throw new IllegalArgumentException("the largest convex piece has " + piece.length
                    + " points: too few for a merge to illustrate");
        }
        top = (DelaunayStep.Merged) steps.get(end);
        int begin = end;
        while (begin > 0 && !(steps.get(begin - 1) instanceof DelaunayStep.Merged)
                && !(steps.get(begin - 1) instanceof DelaunayStep.Joined)) {
            begin--;
        }
        topMerge = steps.subList(begin, end + 1);
    }

    /**
     * Writes Illustrations 5-14 for the largest convex piece of {@code polygon} into {@code dir},
     * named {@code PREFIXillustration-NN-...png}; returns the files.
     */
    public static List<Path> write(Stroke polygon, Path dir, String prefix) throws IOException {
        DelaunayIllustrations d = new DelaunayIllustrations(polygon);
        Map<String, BufferedImage> images = new LinkedHashMap<>();
        images.put("illustration-05-original-convex-polygon.png", d.original());
        images.put("illustration-06-splitting-points-into-lr-subsets.png", d.splitting());
        images.put("illustration-07-draw-edges-and-begin-merging.png", d.lowLevel());
        images.put("illustration-08-base-edge-and-initial-candidates.png", d.baseEdge());
        images.put("illustration-09-circumcircle-contains-next-candidate.png", d.failedTest());
        images.put("illustration-10-edge-deleted.png", d.deleted());
        images.put("illustration-11-selecting-a-new-base-point.png", d.selecting());
        images.put("illustration-12-new-base-point-drawn.png", d.newBase());
        images.put("illustration-13-left-and-right-subsets-merged.png", d.merged());
        images.put("illustration-14-cdt-of-sub-polygon.png", d.cdt());
        return StageFigures.save(images, dir, prefix);
    }

    // ---- the pictures -----------------------------------------------------------------------

    private BufferedImage original() {
        PlaneCanvas c = canvas("5: original convex polygon");
        c.fill(piecePoints, new Color(225, 232, 245));
        c.outline(piecePoints, LEFT, 2f);
        dots(c, 0, sorted.length, PlaneCanvas.INK);
        c.caption("the largest of the stroke's " + pieces + " convex pieces: " + piece.length + " points");
        return c.done();
    }

    private BufferedImage splitting() {
        PlaneCanvas c = canvas("6: splitting points into L and R subsets");
        double top = Double.POSITIVE_INFINITY, bottom = Double.NEGATIVE_INFINITY;
        for (Point2 p : piecePoints) {
            top = Math.min(top, p.y());
            bottom = Math.max(bottom, p.y());
        }
        int leaves = 0;
        for (DelaunayStep s : trace.steps()) {
            if (s instanceof DelaunayStep.Divided d) {
                double x = (point(d.mid() - 1).x() + point(d.mid()).x()) / 2;
                float width = d.hi() - d.lo() == sorted.length ? 3f : 1.5f;
                c.dashed(new Point2(x, top), new Point2(x, bottom), FAINT_BLUE, width);
            } else if (s instanceof DelaunayStep.Joined j) {
                dots(c, j.lo(), j.hi(), leaves++ % 2 == 0 ? LEFT : RIGHT);
            }
        }
        for (int i = 0; i < sorted.length; i++) {
            c.label(point(i), Integer.toString(i + 1), PlaneCanvas.INK);
        }
        c.caption("sorted by x, then y; halved (the odd point left) into " + leaves + " subsets of 2 or 3 points");
        return c.done();
    }

    private BufferedImage lowLevel() {
        PlaneCanvas c = canvas("7: draw edges and begin merging low-level subsets");
        int leaves = 0;
        for (DelaunayStep s : trace.steps()) {
            if (s instanceof DelaunayStep.Joined j) {
                Color color = leaves++ % 2 == 0 ? LEFT : RIGHT;
                drawEdges(c, within(j.edges(), j.lo(), j.hi()), color, 2f);
                dots(c, j.lo(), j.hi(), color);
            }
        }
        DelaunayStep.BaseEdge first = first(trace.steps(), DelaunayStep.BaseEdge.class, s -> true);
        c.line(polygon.point(first.left()), polygon.point(first.right()), BASE, 3f);
        c.caption(leaves + " subsets joined by their edges; the first merge's base edge in green");
        return c.done();
    }

    private BufferedImage baseEdge() {
        DelaunayStep.BaseEdge b = first(topMerge, DelaunayStep.BaseEdge.class, s -> true);
        PlaneCanvas c = canvas("8: base edge and initial candidates");
        sides(c, b.edges());
        c.line(polygon.point(b.left()), polygon.point(b.right()), BASE, 3.5f);
        candidates(c, b.leftCandidates(), "L");
        candidates(c, b.rightCandidates(), "R");
        c.caption("base edge: the lowest common tangent (lowest y, the top here: the pad's y grows downward), with "
                + b.leftCandidates().length + " left and " + b.rightCandidates().length + " right candidates in angle order");
        return c.done();
    }

    private BufferedImage failedTest() {
        DelaunayStep.CircumcircleTest t = failed();
        boolean any = t.contains();
        String side = t.leftSide() ? "left" : "right";
        PlaneCanvas c = canvas(any ? "9: circumcircle of base edge contains next " + side + " candidate"
                : "9: circumcircle of base edge and the " + side + " candidate");
        sides(c, t.edges());
        c.line(polygon.point(t.left()), polygon.point(t.right()), BASE, 3.5f);
        c.line(polygon.point(t.leftSide() ? t.left() : t.right()), polygon.point(t.candidate()), TEST, 3f);
        c.circumcircle(polygon.point(t.left()), polygon.point(t.right()), polygon.point(t.candidate()), TEST, 2f);
        c.ring(polygon.point(t.candidate()), TEST, 8, 2f);
        c.ring(polygon.point(t.next()), TEST, 12, 2.5f);
        c.caption(any ? "the circle through the base edge and the candidate contains the next candidate: the red edge is not Delaunay"
                : "no circumcircle test fails on this piece; shown: a passing one (the next candidate is outside)");
        return c.done();
    }

    private BufferedImage deleted() {
        DelaunayStep.CircumcircleTest t = failed();
        PlaneCanvas c = canvas(t.contains() ? "10: " + (t.leftSide() ? "left" : "right") + " edge deleted from triangulation"
                : "10: no edge deleted");
        int at = trace.steps().indexOf(t);
        if (t.contains() && trace.steps().get(at + 1) instanceof DelaunayStep.EdgeDeleted d) {
            sides(c, d.edges());
            c.line(polygon.point(t.left()), polygon.point(t.right()), BASE, 3.5f);
            c.dashed(polygon.point(d.from()), polygon.point(d.to()), TEST, 2.5f);
            c.ring(polygon.point(t.next()), TEST, 12, 2.5f);
            c.caption("the edge goes (dashed); the next candidate becomes the " + (t.leftSide() ? "left" : "right") + " candidate");
        } else {
            sides(c, t.edges());
            c.line(polygon.point(t.left()), polygon.point(t.right()), BASE, 3.5f);
            c.caption("no edge is deleted on this piece: every candidate edge is Delaunay");
        }
        return c.done();
    }

    private BufferedImage selecting() {
        DelaunayStep.NewBase n = choice();
        PlaneCanvas c = canvas("11: selecting a new base point");
        sides(c, before(n).edges());
        c.line(polygon.point(n.left()), polygon.point(n.right()), BASE, 3.5f);
        if (n.rightCandidate() >= 0) {
            c.circumcircle(polygon.point(n.left()), polygon.point(n.right()), polygon.point(n.rightCandidate()), TEST, 2f);
            c.ring(polygon.point(n.rightCandidate()), RIGHT, 10, 2.5f);
            c.label(polygon.point(n.rightCandidate()), "R", RIGHT);
        }
        if (n.leftCandidate() >= 0) {
            c.ring(polygon.point(n.leftCandidate()), LEFT, 10, 2.5f);
            c.label(polygon.point(n.leftCandidate()), "L", LEFT);
        }
        String why = n.leftCandidate() < 0 ? "only the right side has a candidate"
                : n.rightCandidate() < 0 ? "only the left side has a candidate"
                : n.tookLeft() ? "the circle through the base edge and R contains L: L is chosen"
                : "the circle through the base edge and R does not contain L: R is chosen";
        c.caption(why);
        return c.done();
    }

    private BufferedImage newBase() {
        DelaunayStep.NewBase n = choice();
        PlaneCanvas c = canvas("12: new base point drawn");
        sides(c, n.edges());
        int left = n.tookLeft() ? n.leftCandidate() : n.left();
        int right = n.tookLeft() ? n.right() : n.rightCandidate();
        c.line(polygon.point(n.left()), polygon.point(n.right()), BASE, 1.5f);
        c.line(polygon.point(left), polygon.point(right), BASE, 3.5f);
        c.ring(polygon.point(n.tookLeft() ? left : right), BASE, 10, 2.5f);
        c.caption("the new base edge joins the chosen " + (n.tookLeft() ? "left" : "right") + " point to the other side's base point");
        return c.done();
    }

    private BufferedImage merged() {
        PlaneCanvas c = canvas("13: left and right subsets merged");
        sides(c, top.edges());
        c.caption("no candidate on either side: the " + (top.mid() - top.lo()) + " left and " + (top.hi() - top.mid())
                + " right points are one Delaunay triangulation");
        return c.done();
    }

    private BufferedImage cdt() {
        PlaneCanvas c = new PlaneCanvas(polygon.points());
        c.title("14: CDT of sub-polygon");
        c.fill(polygon.points(), PlaneCanvas.FILL);
        c.outline(polygon.points(), PlaneCanvas.FAINT, 1.5f);
        c.fill(piecePoints, new Color(225, 232, 245));
        int[] t = trace.triangles();
        for (int i = 0; i < t.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                c.line(polygon.point(t[i + k]), polygon.point(t[i + (k + 1) % 3]), LEFT, 1.5f);
            }
        }
        c.caption("the piece's " + t.length / 3 + " triangles within the stroke: the convex piece's CDT is its Delaunay triangulation");
        return c.done();
    }

    // ---- helpers ----------------------------------------------------------------------------

    private static final Color FAINT_BLUE = new Color(120, 140, 200);

    /** The first failing circumcircle test of the last merge, else of any merge, else the last merge's first test. */
    private DelaunayStep.CircumcircleTest failed() {
        DelaunayStep.CircumcircleTest t = first(topMerge, DelaunayStep.CircumcircleTest.class, s -> s.contains() && s.leftSide());
        if (t == null) {
            t = first(topMerge, DelaunayStep.CircumcircleTest.class, DelaunayStep.CircumcircleTest::contains);
        }
        if (t == null) {
            t = first(trace.steps(), DelaunayStep.CircumcircleTest.class, DelaunayStep.CircumcircleTest::contains);
        }
        if (t == null) {
            t = first(topMerge, DelaunayStep.CircumcircleTest.class, s -> true);
        }
        return t;
    }

    /** The last merge's first choice between two candidates, else its first choice. */
    private DelaunayStep.NewBase choice() {
        DelaunayStep.NewBase n = first(topMerge, DelaunayStep.NewBase.class, s -> s.leftCandidate() >= 0 && s.rightCandidate() >= 0);
        return n != null ? n : first(topMerge, DelaunayStep.NewBase.class, s -> true);
    }

    private DelaunayStep before(DelaunayStep s) {
        int at = trace.steps().indexOf(s);
        return trace.steps().get(Math.max(0, at - 1));
    }

    private static <T extends DelaunayStep> T first(List<DelaunayStep> steps, Class<T> kind, Predicate<T> test) {
        for (DelaunayStep s : steps) {
            if (kind.isInstance(s) && test.test(kind.cast(s))) {
                return kind.cast(s);
            }
        }
        return null;
    }

    /** A canvas fitted to the piece, the stroke faint behind it. */
    private PlaneCanvas canvas(String title) {
        PlaneCanvas c = new PlaneCanvas(piecePoints);
        c.fill(polygon.points(), PlaneCanvas.FILL);
        c.outline(polygon.points(), PlaneCanvas.FAINT, 1.5f);
        c.title(title);
        return c;
    }

    /** The edges of the last merge's two subsets in their colours, their points dotted. */
    private void sides(PlaneCanvas c, int[] edges) {
        for (int i = 0; i < edges.length; i += 2) {
            boolean l = rank(edges[i]) < top.mid() && rank(edges[i + 1]) < top.mid();
            boolean r = rank(edges[i]) >= top.mid() && rank(edges[i + 1]) >= top.mid();
            c.line(polygon.point(edges[i]), polygon.point(edges[i + 1]), l ? LEFT : r ? RIGHT : EDGE, 1.8f);
        }
        dots(c, top.lo(), top.mid(), LEFT);
        dots(c, top.mid(), top.hi(), RIGHT);
    }

    private void candidates(PlaneCanvas c, int[] candidates, String side) {
        for (int i = 0; i < candidates.length; i++) {
            Point2 p = polygon.point(candidates[i]);
            c.ring(p, side.equals("L") ? LEFT : RIGHT, 10, 2.5f);
            c.label(p, side + (i + 1), side.equals("L") ? LEFT : RIGHT);
        }
    }

    private void drawEdges(PlaneCanvas c, int[] edges, Color color, float width) {
        for (int i = 0; i < edges.length; i += 2) {
            c.line(polygon.point(edges[i]), polygon.point(edges[i + 1]), color, width);
        }
    }

    /** The edges with both ends among sorted points [lo, hi). */
    private int[] within(int[] edges, int lo, int hi) {
        List<Integer> keep = new ArrayList<>();
        for (int i = 0; i < edges.length; i += 2) {
            int a = rank(edges[i]), b = rank(edges[i + 1]);
            if (a >= lo && a < hi && b >= lo && b < hi) {
                keep.add(edges[i]);
                keep.add(edges[i + 1]);
            }
        }
        return keep.stream().mapToInt(Integer::intValue).toArray();
    }

    private void dots(PlaneCanvas c, int lo, int hi, Color color) {
        for (int i = lo; i < hi; i++) {
            c.dot(point(i), color, 5);
        }
    }

    /** The i-th point in the algorithm's order. */
    private Point2 point(int i) {
        return polygon.point(sorted[i]);
    }

    /** A vertex's place in the algorithm's order. */
    private int rank(int vertex) {
        for (int i = 0; i < sorted.length; i++) {
            if (sorted[i] == vertex) {
                return i;
            }
        }
        throw new IllegalArgumentException("vertex " + vertex + " is not in the piece");
    }
}
