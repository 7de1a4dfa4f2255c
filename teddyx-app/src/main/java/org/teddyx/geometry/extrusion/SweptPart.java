package org.teddyx.geometry.extrusion;

import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeValidator;

/**
 * The new part: the base ring swept along the silhouette's axis (Teddy, Section 5.3), scaled to
 * the silhouette's width and turned with it, ended by a rounded cap.
 *
 * <p>The silhouette is the base seen from the side: its plane stands on the base, through the
 * base's centre, along its facing direction (the mean normal of the surface taken away) and
 * along the line between the silhouette's ends, as it lies on the base. The ring is the rim,
 * evenly resampled and laid flat across that facing direction; the sweep starts just above the
 * outline's highest point. The hole reaches a band past the outline, and the first rings cross it
 * in a fillet (in steps of the figure's edge length): leaving the hole's rim along the surface,
 * towards the outline, and curving up to the lift; then each pair of the silhouette's sides places a ring: at
 * its middle, turned with it, scaled by its width over the base's. Where the rest of the
 * silhouette is no longer than half its width the cap begins: half an ellipsoid over the last
 * ring reaching to the silhouette's tip. The rings are joined in the rim's own order, the first
 * to the rim by a zipper at equal shares of their lengths, so the part's triangles turn the way
 * the figure's do.
 */
final class SweptPart {
    /** The new vertices (x, y, z each), numbered from the hole's vertex count on. */
    final double[] positions;
    /** The new triangles, over the hole's vertices and the new ones. */
    final int[] triangles;
    /** How far the cap's apex lies from the base's centre. */
    final double reach;
    /** How many of the new vertices (the first) make the rings that rise from the rim to the lift. */
    final int lifted;

    private SweptPart(double[] positions, int[] triangles, double reach, int lifted) {
        this.positions = positions;
        this.triangles = triangles;
        this.reach = reach;
        this.lifted = lifted;
    }

    /**
     * Sweeps the part's outline {@code outline} (x, y, z per point, in the rim's direction) out of
     * the hole's rim {@code hole} of positions {@code p} (edge length {@code spacing}) along
     * {@code axis}, out of the figure, or into it when {@code inward} (Teddy's digging: the same
     * sweep along the facing direction turned round, so the same triangles, running the same way,
     * face into the cavity, out of the solid that is left).
     *
     * @throws InvalidExtrusionException when the rim seen along the base's facing direction
     * crosses itself, or the silhouette bends more sharply than its width
     */
    static SweptPart sweep(double[] p, int[] hole, double[] outline, double spacing, SilhouetteAxis axis, boolean inward) {
        int[] own = new int[outline.length / 3];
        for (int i = 0; i < own.length; i++) {
            own[i] = i;
        }
        double perimeter = perimeter(outline, own);
        double[] c = centre(outline, own, perimeter), n = facing(outline, own, c);
        if (inward) {
            n = new double[] {-n[0], -n[1], -n[2]};
        }
        // The silhouette's frame: e along its ends (the base seen edge-on), f out towards its tip.
        double w0 = axis.width(0), ex = (axis.rx[0] - axis.lx[0]) / w0, ey = (axis.ry[0] - axis.ly[0]) / w0;
        double mx0 = axis.midX(0), my0 = axis.midY(0);
        double out = (axis.tipX - mx0) * -ey + (axis.tipY - my0) * ex >= 0 ? 1 : -1;
        double fx = -ey * out, fy = ex * out;
        // The same frame on the base: E the ends' direction laid on the base, n out of it, B across.
        double along = ex * n[0] + ey * n[1];
        double[] e3 = {ex - along * n[0], ey - along * n[1], -along * n[2]};
        if (Math.sqrt(dot(e3, e3)) < 0.05) {
            throw new InvalidExtrusionException("the base faces along the line between the silhouette's ends; "
                    + "draw the silhouette's ends across the base");
        }
        normalize(e3);
        double[] b3 = cross(n, e3);
        // The ring: the rim resampled evenly, in (alpha, beta, gamma) on (E, n, B) about the centre.
        int k = Math.max(8, (int) Math.round(perimeter / spacing));
        double[] ring = resampleLoop(outline, own, perimeter, k);
        double[] alpha = new double[k], beta = new double[k], gamma = new double[k];
        double aMin = Double.POSITIVE_INFINITY, aMax = Double.NEGATIVE_INFINITY, gMin = Double.POSITIVE_INFINITY,
                gMax = Double.NEGATIVE_INFINITY, bMin = Double.POSITIVE_INFINITY, bMax = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < k; i++) {
            double[] d = {ring[3 * i] - c[0], ring[3 * i + 1] - c[1], ring[3 * i + 2] - c[2]};
            alpha[i] = dot(d, e3);
            beta[i] = dot(d, n);
            gamma[i] = dot(d, b3);
            aMin = Math.min(aMin, alpha[i]);
            aMax = Math.max(aMax, alpha[i]);
            bMin = Math.min(bMin, beta[i]);
            bMax = Math.max(bMax, beta[i]);
            gMin = Math.min(gMin, gamma[i]);
            gMax = Math.max(gMax, gamma[i]);
        }
        if (!StrokeValidator.isValid(Stroke.of(alpha, gamma, null))) {
            throw new InvalidExtrusionException("the surface under the base loop is too curved to extrude from: seen along "
                    + "its facing direction the rim crosses itself; draw a smaller base loop");
        }
        double ac = 0.5 * (aMin + aMax), gc = 0.5 * (gMin + gMax), widthA = aMax - aMin;
        double h0 = bMax + spacing;
        double[] origin = new double[3];
        for (int q = 0; q < 3; q++) {
            origin[q] = c[q] + ac * e3[q] + gc * b3[q] + h0 * n[q];
        }
        // The sweep starts at the lift, not at the base: the silhouette's heights are squeezed
        // into the rest, so its tip still stands as far out of the base as drawn.
        double tall = (axis.tipX - mx0) * fx + (axis.tipY - my0) * fy;
        double squeeze = Math.max(0.5, (tall - h0) / tall);
        Frame frame = new Frame(origin, e3, n, b3, mx0, my0, ex, ey, fx * squeeze, fy * squeeze);
        double widen = widthA / w0;
        int capFrom = capStart(axis, widen, spacing);
        axis.requireUnfolded(widen, capFrom);

        // The hole's rim, started where it is nearest the ring's first point, resampled as the ring.
        // Both loops are read by their angle about the part's axis, seen along n, so that each
        // point of the ring leaves from the point of the hole's rim straight outside it.
        double turn = 0;
        for (int v = 0; v < k; v++) {
            int w = (v + 1) % k;
            turn += (alpha[v] - ac) * (gamma[w] - gc) - (alpha[w] - ac) * (gamma[v] - gc);
        }
        double sense = turn >= 0 ? 1 : -1, angle0 = Math.atan2(gamma[0] - gc, alpha[0] - ac);
        double[] ringShare = new double[k + 1];
        for (int v = 1; v < k; v++) {
            ringShare[v] = share(Math.atan2(gamma[v] - gc, alpha[v] - ac), angle0, sense);
        }
        ringShare[k] = 1;
        int hm = hole.length, start = 0;
        double[] hs = new double[hm];
        for (int i = 0; i < hm; i++) {
            double[] d = {p[3 * hole[i]] - c[0], p[3 * hole[i] + 1] - c[1], p[3 * hole[i] + 2] - c[2]};
            hs[i] = share(Math.atan2(dot(d, b3) - gc, dot(d, e3) - ac), angle0, sense);
            start = hs[i] < hs[start] ? i : start;
        }
        int[] rim = new int[hm];
        double[] rimShare = new double[hm + 1];
        for (int i = 0; i < hm; i++) {
            rim[i] = hole[(start + i) % hm];
            rimShare[i] = hs[(start + i) % hm];
        }
        rimShare[hm] = 1;
        double[] foot = new double[3 * k];
        for (int v = 0, i = 0; v < k; v++) {
            while (i + 1 < hm && rimShare[i + 1] < ringShare[v]) {
                i++;
            }
            double lo = i == 0 && ringShare[v] < rimShare[0] ? rimShare[hm - 1] - 1 : rimShare[i];
            int a = i == 0 && ringShare[v] < rimShare[0] ? rim[hm - 1] : rim[i], b = a == rim[i] ? rim[(i + 1) % hm] : rim[0];
            double hi = a != rim[i] ? rimShare[0] : i + 1 < hm ? rimShare[i + 1] : 1 + rimShare[0];
            double u = hi > lo ? Math.min(1, Math.max(0, (ringShare[v] - lo) / (hi - lo))) : 0;
            for (int q = 0; q < 3; q++) {
                foot[3 * v + q] = p[3 * a + q] + u * (p[3 * b + q] - p[3 * a + q]);
            }
        }
        double band = 0;
        for (int v = 0; v < k; v++) {
            band = Math.max(band, Math.sqrt(Math.pow(foot[3 * v] - ring[3 * v], 2) + Math.pow(foot[3 * v + 1] - ring[3 * v + 1], 2)
                    + Math.pow(foot[3 * v + 2] - ring[3 * v + 2], 2)));
        }
        int lifts = Math.max(2, (int) Math.ceil((band + h0 - bMin) / spacing));
        int sweeps = capFrom;
        double[] dJ = frame.direction(axis.rx[capFrom] - axis.lx[capFrom], axis.ry[capFrom] - axis.ly[capFrom]);
        double wJ = axis.width(capFrom);
        double[] centreJ = frame.point(axis.midX(capFrom), axis.midY(capFrom)), tip = frame.point(axis.tipX, axis.tipY);
        // The cap stands on the last ring, along its normal in the silhouette's plane, up to the tip's height.
        double[] tJ = cross(b3, dJ);
        double[] toTip = {tip[0] - centreJ[0], tip[1] - centreJ[1], tip[2] - centreJ[2]};
        if (dot(tJ, toTip) < 0 || dot(tJ, toTip) == 0 && dot(tJ, n) < 0) {
            tJ = new double[] {-tJ[0], -tJ[1], -tJ[2]};
        }
        double height = Math.max(0.5 * spacing, dot(tJ, toTip));
        double radius = 0.5 * widen * wJ;
        int caps = Math.max(2, (int) Math.ceil(0.5 * Math.PI * Math.max(height, radius) / spacing));
        int rings = lifts + sweeps + caps - 1;
        double[] at = new double[3 * (rings * k + 1)];
        int r = 0;
        for (int i = 1; i <= lifts; i++, r++) {
            double t = (double) i / lifts;
            for (int v = 0; v < k; v++) {
                for (int q = 0; q < 3; q++) {
                    // A fillet: a quadratic Bezier from the hole's rim, leaving it towards the
                    // part's outline (along the figure's surface), to the lift, arriving along n.
                    double flat = origin[q] + (alpha[v] - ac) * e3[q] + (gamma[v] - gc) * b3[q];
                    at[3 * (r * k + v) + q] = (1 - t) * (1 - t) * foot[3 * v + q] + 2 * t * (1 - t) * ring[3 * v + q] + t * t * flat;
                }
            }
        }
        for (int j = 1; j <= sweeps; j++, r++) {
            double[] centre = frame.point(axis.midX(j), axis.midY(j));
            double[] d = frame.direction(axis.rx[j] - axis.lx[j], axis.ry[j] - axis.ly[j]);
            placeRing(at, r, k, centre, d, b3, axis.width(j) / w0, alpha, gamma, ac, gc);
        }
        for (int i = 1; i < caps; i++, r++) {
            double phi = 0.5 * Math.PI * i / caps;
            double[] centre = new double[3];
            for (int q = 0; q < 3; q++) {
                centre[q] = centreJ[q] + height * Math.sin(phi) * tJ[q];
            }
            placeRing(at, r, k, centre, dJ, b3, wJ / w0 * Math.cos(phi), alpha, gamma, ac, gc);
        }
        double[] apex = new double[3];
        for (int q = 0; q < 3; q++) {
            apex[q] = centreJ[q] + height * tJ[q];
            at[3 * rings * k + q] = apex[q];
        }
        int first = p.length / 3;
        int[] t = stitch(rim, rimShare, ringShare, k, rings, first);
        double reach = Math.sqrt(Math.pow(apex[0] - c[0], 2) + Math.pow(apex[1] - c[1], 2) + Math.pow(apex[2] - c[2], 2));
        return new SweptPart(at, t, reach, lifts * k);
    }

    private static double perimeter(double[] p, int[] loop) {
        double sum = 0;
        for (int i = 0; i < loop.length; i++) {
            sum += distance(p, loop[i], loop[(i + 1) % loop.length]);
        }
        return sum;
    }

    /** The share of a turn from angle0 to angle, turning with {@code sense}, in [0, 1). */
    private static double share(double angle, double angle0, double sense) {
        double s = sense * (angle - angle0) / (2 * Math.PI);
        return s - Math.floor(s);
    }

    /** The rim's centre: the mean of its points, weighted by the length of rim each stands for. */
    private static double[] centre(double[] p, int[] rim, double perimeter) {
        double[] c = new double[3];
        for (int i = 0; i < rim.length; i++) {
            int a = rim[i], b = rim[(i + 1) % rim.length];
            double len = distance(p, a, b);
            for (int k = 0; k < 3; k++) {
                c[k] += 0.5 * len * (p[3 * a + k] + p[3 * b + k]) / perimeter;
            }
        }
        return c;
    }

    /**
     * The base's facing direction, out of the figure. Walking the rim in the kept triangles'
     * direction the hole lies on the right, seen from outside: the rim's vector area points in.
     */
    private static double[] facing(double[] p, int[] rim, double[] c) {
        double[] n = new double[3];
        for (int i = 0; i < rim.length; i++) {
            int a = rim[i], b = rim[(i + 1) % rim.length];
            double ax = p[3 * a] - c[0], ay = p[3 * a + 1] - c[1], az = p[3 * a + 2] - c[2];
            double bx = p[3 * b] - c[0], by = p[3 * b + 1] - c[1], bz = p[3 * b + 2] - c[2];
            n[0] -= ay * bz - az * by;
            n[1] -= az * bx - ax * bz;
            n[2] -= ax * by - ay * bx;
        }
        normalize(n);
        return n;
    }

    /**
     * The first pair where the cap begins: where the rest of the silhouette is no longer than
     * half the ring's width there, or the ring has shrunk to a few edge lengths, but before the tip.
     */
    private static int capStart(SilhouetteAxis axis, double widen, double spacing) {
        int last = axis.pairs() - 2;
        for (int j = 0; j < last; j++) {
            double half = 0.5 * widen * axis.width(j);
            double rest = Math.hypot(axis.tipX - axis.midX(j), axis.tipY - axis.midY(j));
            if (rest <= half || half <= 1.5 * spacing) {
                return j;
            }
        }
        return Math.max(0, last);
    }

    private static void placeRing(double[] at, int r, int k, double[] centre, double[] d, double[] b3, double scale,
            double[] alpha, double[] gamma, double ac, double gc) {
        for (int v = 0; v < k; v++) {
            for (int q = 0; q < 3; q++) {
                at[3 * (r * k + v) + q] = centre[q] + scale * ((alpha[v] - ac) * d[q] + (gamma[v] - gc) * b3[q]);
            }
        }
    }

    /**
     * The triangles: the rim zipped to the first ring at equal shares of their lengths, each ring
     * to the next, the last to the apex; each band runs against the ring before it, as the rim's
     * kept triangles run along it.
     */
    private static int[] stitch(int[] rim, double[] shareX, double[] ringShare, int k, int rings, int first) {
        int m = rim.length;
        int[] t = new int[3 * (m + k + 2 * k * (rings - 1) + k)];
        int f = 0;
        int i = 0, j = 0;
        while (i < m || j < k) {
            boolean advanceRim = j == k || i < m && shareX[i + 1] <= ringShare[j + 1];
            if (advanceRim) {
                f = triangle(t, f, rim[(i + 1) % m], rim[i], first + j % k);
                i++;
            } else {
                f = triangle(t, f, rim[i % m], first + j, first + (j + 1) % k);
                j++;
            }
        }
        for (int r = 0; r + 1 < rings; r++) {
            int x = first + r * k, y = x + k;
            for (int v = 0; v < k; v++) {
                int w = (v + 1) % k;
                f = triangle(t, f, x + w, x + v, y + v);
                f = triangle(t, f, x + w, y + v, y + w);
            }
        }
        int last = first + (rings - 1) * k, apex = first + rings * k;
        for (int v = 0; v < k; v++) {
            f = triangle(t, f, last + (v + 1) % k, last + v, apex);
        }
        return t;
    }

    private static int triangle(int[] t, int f, int a, int b, int c) {
        t[f] = a;
        t[f + 1] = b;
        t[f + 2] = c;
        return f + 3;
    }

    /** {@code k} points at equal shares of the rim's length, the first at its first vertex. */
    private static double[] resampleLoop(double[] p, int[] rim, double perimeter, int k) {
        int m = rim.length;
        double[] out = new double[3 * k];
        int seg = 0;
        double start = 0;
        for (int i = 0; i < k; i++) {
            double u = perimeter * i / k;
            double len = distance(p, rim[seg], rim[(seg + 1) % m]);
            while (seg + 1 < m && start + len < u) {
                start += len;
                seg++;
                len = distance(p, rim[seg], rim[(seg + 1) % m]);
            }
            double s = len > 0 ? Math.min(1, Math.max(0, (u - start) / len)) : 0;
            int a = rim[seg], b = rim[(seg + 1) % m];
            for (int q = 0; q < 3; q++) {
                out[3 * i + q] = p[3 * a + q] + s * (p[3 * b + q] - p[3 * a + q]);
            }
        }
        return out;
    }

    /**
     * The silhouette's plane placed on the base: (e, f) about the ends' middle onto (E, n) about
     * the origin, f carrying the squeeze of the heights.
     */
    private record Frame(double[] origin, double[] e3, double[] n, double[] b3, double mx, double my,
            double ex, double ey, double fx, double fy) {
        double[] point(double x, double y) {
            double u = (x - mx) * ex + (y - my) * ey, w = (x - mx) * fx + (y - my) * fy;
            return new double[] {origin[0] + u * e3[0] + w * n[0], origin[1] + u * e3[1] + w * n[1], origin[2] + u * e3[2] + w * n[2]};
        }

        double[] direction(double dx, double dy) {
            double u = dx * ex + dy * ey, w = dx * fx + dy * fy, len = Math.hypot(u, w);
            return new double[] {(u * e3[0] + w * n[0]) / len, (u * e3[1] + w * n[1]) / len, (u * e3[2] + w * n[2]) / len};
        }
    }

    private static double distance(double[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static void normalize(double[] a) {
        double len = Math.sqrt(dot(a, a));
        a[0] /= len;
        a[1] /= len;
        a[2] /= len;
    }
}
