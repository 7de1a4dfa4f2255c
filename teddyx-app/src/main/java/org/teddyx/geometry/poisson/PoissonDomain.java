package org.teddyx.geometry.poisson;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.DoubleBinaryOperator;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.Triangulator;

/**
 * The stroke's interior triangulated evenly for the Poisson inflation: the stroke's edges cut to
 * at most the spacing, the inside filled with a hexagonal lattice of that spacing (its points
 * kept off the stroke by half a spacing, where they would make slivers), the exact CDT of both,
 * and then the midpoint added to every chord, an inner edge between two points of the stroke:
 * the figure's two halves share the stroke's points, so a chord would be an edge of four faces,
 * and a triangle of stroke points only (in a part of the stroke narrower than the lattice) would
 * be the same face in both halves, at height 0.
 */
public final class PoissonDomain {
    /** How close to the stroke a lattice point may lie, in spacings. */
    private static final double CLEARANCE = 0.5;

    private final Triangulation triangulation;
    private final int boundary;

    private PoissonDomain(Triangulation triangulation, int boundary) {
        this.triangulation = triangulation;
        this.boundary = boundary;
    }

    /**
     * The domain of a validated stroke at the given spacing (positive).
     *
     * @throws IllegalArgumentException when the spacing is not positive and finite
     */
    public static PoissonDomain of(Stroke polygon, double spacing) {
        return of(polygon, spacing, true);
    }

    /**
     * The same, with or without the rim rings: they serve a height that rises like the square
     * root of the distance from the rim; a flat face (a cut face) wants the lattice alone, whose
     * triangles at the rim are as even as inside.
     */
    public static PoissonDomain of(Stroke polygon, double spacing, boolean withRimRings) {
        if (!(spacing > 0) || !Double.isFinite(spacing)) {
            throw new IllegalArgumentException("the spacing must be positive and finite, got " + spacing);
        }
        Stroke rim = resample(polygon, spacing);
        double[][] lattice = lattice(rim, spacing);
        double[][] rings = withRimRings ? rimRings(rim, spacing) : new double[2][0];
        double[][] inner = {concat(lattice[0], rings[0]), concat(lattice[1], rings[1])};
        Triangulation t = withoutRimTriangles(rim, inner);
        // Even out the angles where the lattice meets the stroke: each lattice point moved to the
        // mean of its neighbours a few times (the rim rings stay), then the CDT again.
        inner = relaxed(t, rim.size(), lattice[0].length);
        t = withoutRimTriangles(rim, inner);
        return new PoissonDomain(t, rim.size());
    }

    /**
     * The domain of a validated stroke graded where {@code local} (the spacing wanted at a point,
     * at most {@code spacing}) asks for a finer one: a thin limb or a tip, whose figure bends
     * round in a few of the lattice's spacings. The stroke's edges are cut to the local spacing
     * and the rim rings set at it; the lattice is the even domain's; then every triangle longer
     * than {@link #REFINED_EDGE} times the local spacing at its centroid gets its centroid, a few
     * rounds, before the relaxation. Where {@code local} never falls below
     * {@link #GRADED_BELOW} of the spacing, this is {@link #of(Stroke, double)}, point for point.
     */
    public static PoissonDomain graded(Stroke polygon, double spacing, DoubleBinaryOperator local) {
        if (!(spacing > 0) || !Double.isFinite(spacing)) {
            throw new IllegalArgumentException("the spacing must be positive and finite, got " + spacing);
        }
        DoubleBinaryOperator h = (x, y) -> Math.min(spacing, local.applyAsDouble(x, y));
        Stroke rim = resample(polygon, spacing, h);
        double[][] lattice = lattice(rim, spacing);
        double[][] rings = rimRings(rim, spacing, h);
        double[][] movable = lattice;
        Triangulation t = withoutRimTriangles(rim, join(movable, rings));
        for (int round = 0; round < REFINEMENT_ROUNDS; round++) {
            double[][] more = centroidsOfLong(t, spacing, h);
            if (more[0].length == 0) {
                break;
            }
            movable = join(movable, more);
            t = withoutRimTriangles(rim, join(movable, rings));
        }
        double[][] inner = relaxed(t, rim.size(), movable[0].length);
        t = withoutRimTriangles(rim, inner);
        return new PoissonDomain(t, rim.size());
    }

    /** Below this share of the spacing, the local spacing grades the domain. */
    static final double GRADED_BELOW = 0.9;

    /** Whether a local spacing of {@code local} grades a domain of {@code spacing} ({@link #graded}). */
    public static boolean isGraded(double local, double spacing) {
        return local < GRADED_BELOW * spacing;
    }
    /** A graded triangle's longest edge may be this many local spacings long before it gets its centroid. */
    static final double REFINED_EDGE = 1.4;
    /** Rounds of centroids: each one halves, about, a graded triangle's edges. */
    private static final int REFINEMENT_ROUNDS = 6;

    /** The centroids of the triangles whose longest edge is over {@link #REFINED_EDGE} local spacings, where the domain is graded. */
    private static double[][] centroidsOfLong(Triangulation t, double spacing, DoubleBinaryOperator h) {
        double[] x = t.xs(), y = t.ys();
        int[] tris = t.flatTriangles();
        List<double[]> found = new ArrayList<>();
        for (int c = 0; c < tris.length; c += 3) {
            int a = tris[c], b = tris[c + 1], d = tris[c + 2];
            double cx = (x[a] + x[b] + x[d]) / 3, cy = (y[a] + y[b] + y[d]) / 3;
            double wanted = h.applyAsDouble(cx, cy);
            if (wanted >= GRADED_BELOW * spacing) {
                continue;
            }
            double longest = Math.max(Math.hypot(x[b] - x[a], y[b] - y[a]),
                    Math.max(Math.hypot(x[d] - x[b], y[d] - y[b]), Math.hypot(x[a] - x[d], y[a] - y[d])));
            if (longest > REFINED_EDGE * wanted) {
                found.add(new double[] {cx, cy});
            }
        }
        double[][] out = new double[2][found.size()];
        for (int i = 0; i < found.size(); i++) {
            out[0][i] = found.get(i)[0];
            out[1][i] = found.get(i)[1];
        }
        return out;
    }

    private static double[][] join(double[][] a, double[][] b) {
        return new double[][] {concat(a[0], b[0]), concat(a[1], b[1])};
    }

    /** Rounds of the inner points' relaxation: enough to even the seam between lattice and stroke. */
    private static final int RELAXATION_ROUNDS = 4;
    /** Rounds of chord midpoints; one or two suffice in practice. */
    private static final int CHORD_ROUNDS = 8;

    /** The CDT with chords' midpoints added until no inner edge joins two points of the stroke. */
    private static Triangulation withoutRimTriangles(Stroke rim, double[][] inner) {
        Triangulation t = Triangulator.triangulateWithInnerPoints(rim, inner[0], inner[1]);
        for (int round = 0; round < CHORD_ROUNDS; round++) {
            double[][] more = midpointsOfChords(t, rim.size());
            if (more[0].length == 0) {
                return t;
            }
            inner = new double[][] {concat(inner[0], more[0]), concat(inner[1], more[1])};
            t = Triangulator.triangulateWithInnerPoints(rim, inner[0], inner[1]);
        }
        throw new IllegalStateException("chords remain after " + CHORD_ROUNDS + " rounds of splitting");
    }

    /**
     * The inner points after the relaxation rounds: the first {@code movable} after the boundary
     * move, the rest stay; a point is kept where moving it would turn a triangle over.
     */
    private static double[][] relaxed(Triangulation t, int boundary, int movable) {
        List<Point2> pts = t.points();
        int n = pts.size();
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = pts.get(i).x();
            y[i] = pts.get(i).y();
        }
        int[] tris = t.flatTriangles();
        for (int round = 0; round < RELAXATION_ROUNDS; round++) {
            double[] sx = new double[n], sy = new double[n];
            int[] count = new int[n];
            for (int c = 0; c < tris.length; c++) {
                int u = tris[c], v = tris[c - c % 3 + (c % 3 + 1) % 3];
                sx[u] += x[v];
                sy[u] += y[v];
                count[u]++;
                sx[v] += x[u];
                sy[v] += y[u];
                count[v]++;
            }
            double[] nx = x.clone(), ny = y.clone();
            for (int i = boundary; i < boundary + movable; i++) {
                nx[i] = sx[i] / count[i];
                ny[i] = sy[i] / count[i];
            }
            // A triangle that would turn over keeps its inner corners where they were.
            for (int c = 0; c < tris.length; c += 3) {
                int a = tris[c], b = tris[c + 1], d = tris[c + 2];
                double before = (x[b] - x[a]) * (y[d] - y[a]) - (y[b] - y[a]) * (x[d] - x[a]);
                double after = (nx[b] - nx[a]) * (ny[d] - ny[a]) - (ny[b] - ny[a]) * (nx[d] - nx[a]);
                if (after * before <= 0) {
                    for (int v : new int[] {a, b, d}) {
                        nx[v] = x[v];
                        ny[v] = y[v];
                    }
                }
            }
            x = nx;
            y = ny;
        }
        return new double[][] {Arrays.copyOfRange(x, boundary, n), Arrays.copyOfRange(y, boundary, n)};
    }

    /** The triangulation: the stroke's points (resampled) first, then the inner points. */
    public Triangulation triangulation() {
        return triangulation;
    }

    /** How many of the points are on the stroke: the first ones. */
    public int boundaryPoints() {
        return boundary;
    }

    /** The stroke with every edge longer than the spacing cut into equal pieces no longer than it. */
    static Stroke resample(Stroke polygon, double spacing) {
        return resample(polygon, spacing, (x, y) -> spacing);
    }

    /** The stroke with every edge cut into equal pieces no longer than the local spacing at its ends and middle. */
    public static Stroke resample(Stroke polygon, double spacing, DoubleBinaryOperator local) {
        List<Point2> out = new ArrayList<>();
        int n = polygon.size();
        for (int i = 0; i < n; i++) {
            Point2 a = polygon.point(i), b = polygon.point((i + 1) % n);
            double step = Math.min(local.applyAsDouble(a.x(), a.y()), local.applyAsDouble(b.x(), b.y()));
            step = Math.min(step, local.applyAsDouble((a.x() + b.x()) / 2, (a.y() + b.y()) / 2));
            step = step < GRADED_BELOW * spacing ? step : spacing;
            int pieces = (int) Math.ceil(Math.hypot(b.x() - a.x(), b.y() - a.y()) / step);
            out.add(a);
            for (int k = 1; k < pieces; k++) {
                double t = k / (double) pieces;
                out.add(new Point2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())));
            }
        }
        return Stroke.of(out);
    }

    /**
     * The hexagonal lattice points inside the polygon and at least {@link #CLEARANCE} spacings from
     * its edges. Inside is decided row by row with the half-open crossing rule, which counts a
     * vertex on the row once, so it needs no tolerance.
     */
    static double[][] lattice(Stroke rim, double spacing) {
        int n = rim.size();
        double minX = Double.POSITIVE_INFINITY, maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            minX = Math.min(minX, rim.x(i));
            maxX = Math.max(maxX, rim.x(i));
            minY = Math.min(minY, rim.y(i));
            maxY = Math.max(maxY, rim.y(i));
        }
        EdgeBuckets near = new EdgeBuckets(rim, CLEARANCE * spacing);
        double rowStep = spacing * Math.sqrt(3) / 2;
        List<double[]> kept = new ArrayList<>();
        double[] crossings = new double[16];
        for (int row = 0; ; row++) {
            double y = minY + (row + 0.5) * rowStep;
            if (y >= maxY) {
                break;
            }
            int c = 0;
            for (int i = 0; i < n; i++) {
                double ya = rim.y(i), yb = rim.y((i + 1) % n);
                if ((ya > y) != (yb > y)) {
                    double xa = rim.x(i), xb = rim.x((i + 1) % n);
                    if (c == crossings.length) {
                        crossings = Arrays.copyOf(crossings, 2 * c);
                    }
                    crossings[c++] = xa + (y - ya) / (yb - ya) * (xb - xa);
                }
            }
            Arrays.sort(crossings, 0, c);
            double shift = (row % 2) * spacing / 2;
            for (int k = 0; k + 1 < c; k += 2) {
                double from = crossings[k], to = crossings[k + 1];
                double first = minX + shift + Math.ceil((from - minX - shift) / spacing) * spacing;
                for (double x = first; x < to; x += spacing) {
                    if (!near.within(x, y)) {
                        kept.add(new double[] {x, y});
                    }
                }
            }
        }
        double[][] out = new double[2][kept.size()];
        for (int i = 0; i < kept.size(); i++) {
            out[0][i] = kept.get(i)[0];
            out[1][i] = kept.get(i)[1];
        }
        return out;
    }

    /** Rings of points between the stroke and the lattice's clearance, beside each stroke point. */
    private static final int RIM_RINGS = 3;

    /**
     * Points along the inward normal of each stroke point at (k / RIM_RINGS)^2 of the lattice's
     * clearance, k = 1 .. RIM_RINGS - 1. The height sqrt(f) rises like the square root of the
     * distance from the stroke, so a lattice alone leaves one steep step at the rim, a long facet
     * that a remeshing projects onto as a flat band; with these rings the rim rises in even steps
     * of height. A ring point is left out where it would lie outside or nearer another part of the
     * stroke than its own (a narrow neck, a sharp corner).
     */
    static double[][] rimRings(Stroke rim, double spacing) {
        return rimRings(rim, spacing, (x, y) -> spacing);
    }

    /** The rim rings at the local spacing of each stroke point (the even domain's where it is not graded). */
    private static double[][] rimRings(Stroke rim, double spacing, DoubleBinaryOperator local) {
        int n = rim.size();
        double twice = 0;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            twice += rim.x(i) * rim.y(j) - rim.x(j) * rim.y(i);
        }
        double inward = twice > 0 ? 1 : -1;  // counter-clockwise: the inside is left of each edge
        EdgeBuckets near = new EdgeBuckets(rim, CLEARANCE * spacing);
        List<double[]> found = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            int a = (i + n - 1) % n, b = (i + 1) % n;
            double dx = rim.x(b) - rim.x(a), dy = rim.y(b) - rim.y(a);
            double len = Math.hypot(dx, dy);
            if (len == 0) {
                continue;
            }
            double nx = -dy / len * inward, ny = dx / len * inward;
            double wanted = local.applyAsDouble(rim.x(i), rim.y(i));
            double here = wanted < GRADED_BELOW * spacing ? wanted : spacing;
            for (int k = 1; k < RIM_RINGS; k++) {
                double d = CLEARANCE * here * (k / (double) RIM_RINGS) * (k / (double) RIM_RINGS);
                double px = rim.x(i) + d * nx, py = rim.y(i) + d * ny;
                if (near.distance(px, py) > 0.8 * d && inside(rim, px, py)) {
                    found.add(new double[] {px, py});
                }
            }
        }
        double[][] out = new double[2][found.size()];
        for (int i = 0; i < found.size(); i++) {
            out[0][i] = found.get(i)[0];
            out[1][i] = found.get(i)[1];
        }
        return out;
    }

    /** Whether (x, y) lies inside the polygon (crossing number, half-open rule). */
    private static boolean inside(Stroke rim, double x, double y) {
        boolean in = false;
        int n = rim.size();
        for (int i = 0, j = n - 1; i < n; j = i++) {
            double yi = rim.y(i), yj = rim.y(j);
            if ((yi > y) != (yj > y) && x < rim.x(j) + (y - yj) / (yi - yj) * (rim.x(i) - rim.x(j))) {
                in = !in;
            }
        }
        return in;
    }

    /** The midpoints of the inner edges whose ends are both on the stroke (of m points), each once. */
    private static double[][] midpointsOfChords(Triangulation t, int m) {
        List<Point2> pts = t.points();
        List<double[]> found = new ArrayList<>();
        for (Triangle tri : t.triangles()) {
            for (int i = 0; i < 3; i++) {
                int u = tri.corner(i), v = tri.corner((i + 1) % 3);
                // Each inner edge is seen from both its triangles: take it from the side where u < v.
                boolean strokeEdge = v == (u + 1) % m || u == (v + 1) % m;
                if (u < m && v < m && u < v && !strokeEdge) {
                    Point2 a = pts.get(u), b = pts.get(v);
                    found.add(new double[] {(a.x() + b.x()) / 2, (a.y() + b.y()) / 2});
                }
            }
        }
        double[][] out = new double[2][found.size()];
        for (int i = 0; i < found.size(); i++) {
            out[0][i] = found.get(i)[0];
            out[1][i] = found.get(i)[1];
        }
        return out;
    }

    private static double[] concat(double[] a, double[] b) {
        double[] out = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    /** The polygon's edges in square buckets, to ask whether a point lies within a distance of any. */
    private static final class EdgeBuckets {
        private final Stroke rim;
        private final double reach, minX, minY;
        private final int columns, rows;
        private final int[][] cells;

        EdgeBuckets(Stroke rim, double reach) {
            this.rim = rim;
            this.reach = reach;
            double x0 = Double.POSITIVE_INFINITY, y0 = Double.POSITIVE_INFINITY, x1 = Double.NEGATIVE_INFINITY, y1 = Double.NEGATIVE_INFINITY;
            for (int i = 0; i < rim.size(); i++) {
                x0 = Math.min(x0, rim.x(i));
                x1 = Math.max(x1, rim.x(i));
                y0 = Math.min(y0, rim.y(i));
                y1 = Math.max(y1, rim.y(i));
            }
            minX = x0 - reach;
            minY = y0 - reach;
            columns = Math.max(1, (int) Math.ceil((x1 - x0 + 2 * reach) / reach));
            rows = Math.max(1, (int) Math.ceil((y1 - y0 + 2 * reach) / reach));
            int[] counts = new int[columns * rows];
            int[][] lists = null;
            int n = rim.size();
            for (int pass = 0; pass < 2; pass++) {
                for (int i = 0; i < n; i++) {
                    double ax = rim.x(i), ay = rim.y(i), bx = rim.x((i + 1) % n), by = rim.y((i + 1) % n);
                    int c0 = column(Math.min(ax, bx)), c1 = column(Math.max(ax, bx));
                    int r0 = row(Math.min(ay, by)), r1 = row(Math.max(ay, by));
                    for (int r = r0; r <= r1; r++) {
                        for (int c = c0; c <= c1; c++) {
                            int cell = r * columns + c;
                            if (pass == 0) {
                                counts[cell]++;
                            } else {
                                lists[cell][--counts[cell]] = i;
                            }
                        }
                    }
                }
                if (pass == 0) {
                    lists = new int[columns * rows][];
                    for (int k = 0; k < counts.length; k++) {
                        lists[k] = new int[counts[k]];
                    }
                }
            }
            cells = lists;
        }

        private int column(double x) {
            return Math.min(columns - 1, Math.max(0, (int) ((x - minX) / reach)));
        }

        private int row(double y) {
            return Math.min(rows - 1, Math.max(0, (int) ((y - minY) / reach)));
        }

        /** The distance from (x, y) to the nearest edge, when it is below the reach; the reach otherwise. */
        double distance(double x, double y) {
            int c = column(x), r = row(y);
            int n = rim.size();
            double best = reach;
            for (int rr = Math.max(0, r - 1); rr <= Math.min(rows - 1, r + 1); rr++) {
                for (int cc = Math.max(0, c - 1); cc <= Math.min(columns - 1, c + 1); cc++) {
                    for (int i : cells[rr * columns + cc]) {
                        best = Math.min(best, distance(x, y, rim.x(i), rim.y(i), rim.x((i + 1) % n), rim.y((i + 1) % n)));
                    }
                }
            }
            return best;
        }

        /** Whether (x, y) lies closer than the reach to an edge. */
        boolean within(double x, double y) {
            int c = column(x), r = row(y);
            int n = rim.size();
            for (int rr = Math.max(0, r - 1); rr <= Math.min(rows - 1, r + 1); rr++) {
                for (int cc = Math.max(0, c - 1); cc <= Math.min(columns - 1, c + 1); cc++) {
                    for (int i : cells[rr * columns + cc]) {
                        double ax = rim.x(i), ay = rim.y(i), bx = rim.x((i + 1) % n), by = rim.y((i + 1) % n);
                        if (distance(x, y, ax, ay, bx, by) < reach) {
                            return true;
                        }
                    }
                }
            }
            return false;
        }

        private static double distance(double px, double py, double ax, double ay, double bx, double by) {
            double dx = bx - ax, dy = by - ay;
            double len2 = dx * dx + dy * dy;
            double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
            return Math.hypot(px - ax - t * dx, py - ay - t * dy);
        }
    }
}
