package org.teddyx.geometry.triangulation;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeOrientation;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The triangulation stage (thesis Section II). The thesis's route: convex split
 * ({@link ConvexSplit}), the divide-and-conquer Delaunay triangulation of each convex piece
 * ({@link DelaunayDivideAndConquer}), joined into the approximate CDT; then Lawson flips
 * ({@link LawsonFlips}) of every non-boundary edge that is not locally Delaunay give the exact
 * CDT ({@link #stages}).
 *
 * <p>{@link TriangulationMethod#EXACT} computes that same exact CDT by the faster route of
 * {@link ConstrainedDelaunay} (Delaunay of all points, then edge recovery): the thesis's walk to
 * the point that restores the majority sign goes round a whole concavity for every concave point
 * in it, which is quadratic on large strokes with deep concavities. Tests check that both routes
 * give the same triangles, and that they equal JTS's.
 */
public final class Triangulator {
    private Triangulator() {}

    /**
     * Every stage of the thesis's route, for pictures and tests: the convex pieces and the
     * diagonals between them, the joined approximate CDT, and the exact CDT Lawson's flips make
     * of it (with the number of flips).
     */
    public record Stages(Stroke polygon, List<int[]> convexPieces, List<int[]> diagonals,
            Triangulation approximate, Triangulation flipped, int flips) { }

    /**
     * Triangulates a stroke after validating it.
     *
     * @throws org.teddyx.geometry.stroke.InvalidStrokeException when it does not bound a simple polygon
     */
    public static Triangulation triangulate(Stroke stroke, TriangulationMethod method) {
        return triangulateValid(StrokeValidator.validate(stroke), method);
    }

    /** Triangulates a stroke the caller has validated ({@link StrokeValidator#validate}). */
    public static Triangulation triangulateValid(Stroke polygon, TriangulationMethod method) {
        double[] x = polygon.xs(), y = polygon.ys();
        int[] tris = switch (method) {
            case THESIS -> approximate(x, y, split(polygon, x, y));
            case EXACT -> ConstrainedDelaunay.triangulate(x, y, StrokeOrientation.of(polygon).determinantSign());
        };
        return Triangulation.adopt(x, y, tris);
    }

    /**
     * The exact CDT of a validated stroke with more vertices inside it (Steiner points: each
     * strictly inside the polygon, none repeated). The triangulation's points are the stroke's,
     * then the inner ones, in the order given.
     */
    public static Triangulation triangulateWithInnerPoints(Stroke polygon, double[] innerX, double[] innerY) {
        int m = polygon.size(), k = innerX.length;
        double[] x = Arrays.copyOf(polygon.xs(), m + k), y = Arrays.copyOf(polygon.ys(), m + k);
        System.arraycopy(innerX, 0, x, m, k);
        System.arraycopy(innerY, 0, y, m, k);
        return Triangulation.adopt(x, y, ConstrainedDelaunay.triangulate(x, y, m, StrokeOrientation.of(polygon).determinantSign()));
    }

    /** Every stage of a stroke the caller has validated. */
    public static Stages stages(Stroke polygon) {
        double[] x = polygon.xs(), y = polygon.ys();
        ConvexSplit.Result split = split(polygon, x, y);
        int[] tris = approximate(x, y, split);
        Triangulation approximate = Triangulation.of(x, y, tris);
        int flips = LawsonFlips.run(x, y, tris, TriangleAdjacency.neighbors(tris));
        return new Stages(polygon, split.pieces(), split.diagonals(), approximate, Triangulation.adopt(x, y, tris), flips);
    }

    /**
     * The divide-and-conquer Delaunay triangulation of one convex piece of a stroke (a list of
     * its vertex indices, as {@link Stages#convexPieces()} gives them), recorded step by step by
     * the same code that triangulates every stroke.
     */
    public static DelaunayTrace delaunayTrace(Stroke polygon, int[] piece) {
        List<DelaunayStep> steps = new ArrayList<>();
        IntList out = new IntList(3 * piece.length);
        int[] sorted = new DelaunayDivideAndConquer().triangulate(polygon.xs(), polygon.ys(), piece, out, steps);
        return new DelaunayTrace(sorted, steps, out.toArray());
    }

    private static ConvexSplit.Result split(Stroke polygon, double[] x, double[] y) {
        return ConvexSplit.split(x, y, StrokeOrientation.of(polygon).determinantSign());
    }

    private static int[] approximate(double[] x, double[] y, ConvexSplit.Result split) {
        IntList out = new IntList(3 * x.length);
        DelaunayDivideAndConquer delaunay = new DelaunayDivideAndConquer();
        for (int[] piece : split.pieces()) {
            delaunay.triangulate(x, y, piece, out);
        }
        return out.toArray();
    }
}
