package org.teddyx.geometry.remesh;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.Vec3;

/**
 * The remesher's target edge length at each vertex, from the surface's curvature (after Dunyach
 * et al. 2013, "Adaptive remeshing for real-time mesh deformation"): short where the figure
 * bends sharply (thin limbs, tips, the rim of a flat part), long where it is flat, scaled so the
 * whole figure gets about the triangles it is allowed, and graded so that neighbouring sizes
 * differ by a bounded amount. The angle between two neighbouring faces is about the curvature
 * across their edge times the distance between their centroids, so a length inversely
 * proportional to the largest curvature bounds that angle everywhere at once; Dunyach's chordal
 * error gives the same law for small errors. See docs/inflation.md for the measurements.
 */
final class CurvatureSizing {
    /**
     * The shortest length allowed, as a fraction of the uniform one. With the longest, it keeps
     * the edge-length spread (std / mean) low: a range of 0.3 to 1.6 sized the thin limbs better
     * but spread the lengths to 0.6, over the bound of 0.35; 0.6 to 1.25 spread them to 0.25-0.35,
     * and a sculpted region, which mixes the figure's lengths with its own, then went over the bound
     * (docs/inflation.md).
     */
    static final double MIN_RATIO = 0.75;
    /** The longest length allowed, as a multiple of the uniform one. */
    static final double MAX_RATIO = 1.15;
    /** How fast the length may grow away from a short one: per unit of distance along an edge. */
    static final double GRADATION = 0.2;

    private final HalfEdgeMesh mesh;

    private CurvatureSizing(HalfEdgeMesh mesh) {
        this.mesh = mesh;
    }

    /**
     * Writes each live vertex's target length into {@code size} (grown as needed, returned):
     * inversely proportional to its largest curvature, within [{@link #MIN_RATIO},
     * {@link #MAX_RATIO}] times {@code uniform}, graded, and scaled for about {@code triangles}
     * triangles over the mesh's surface.
     */
    static double[] sizes(HalfEdgeMesh mesh, double uniform, int triangles, double[] size) {
        return new CurvatureSizing(mesh).compute(uniform, triangles, size);
    }

    private double[] compute(double uniform, int triangles, double[] size) {
        int slots = mesh.vertexSlots();
        double[] out = size.length >= slots ? size : new double[slots];
        double[] area = new double[slots];
        double[] kappa = smoothed(curvature(area));
        double lo = MIN_RATIO * uniform, hi = MAX_RATIO * uniform;
        // The length is c / kappa, clamped; the count of triangles falls as c grows: bisect on c
        // (in log space, over a range wide enough for any figure) for the budget.
        double cLo = 1e-6 * uniform, cHi = 1e6 * uniform;
        for (int i = 0; i < 60; i++) {
            double c = Math.sqrt(cLo * cHi);
            if (count(kappa, area, c, lo, hi) > triangles) {
                cLo = c;
            } else {
                cHi = c;
            }
        }
        for (int v = 0; v < slots; v++) {
            out[v] = mesh.isVertexDeleted(v) ? uniform : clamp(cHi / kappa[v], lo, hi);
        }
        grade(out);
        // The grading only shortens; scale back to the budget, never past the bounds.
        double predicted = 0;
        for (int v = 0; v < slots; v++) {
            if (!mesh.isVertexDeleted(v)) {
                predicted += area[v] * PER_AREA / (out[v] * out[v]);
            }
        }
        double scale = predicted > triangles ? Math.sqrt(predicted / triangles) : 1;
        for (int v = 0; v < slots; v++) {
            out[v] = Math.min(hi, out[v] * scale);
        }
        return out;
    }

    /** Triangles per unit of area at unit edge length: two equilateral triangles of area sqrt(3)/4 per vertex. */
    private static final double PER_AREA = 4 / Math.sqrt(3);

    private double count(double[] kappa, double[] area, double c, double lo, double hi) {
        double sum = 0;
        for (int v = 0; v < kappa.length; v++) {
            if (!mesh.isVertexDeleted(v)) {
                double l = clamp(c / kappa[v], lo, hi);
                sum += area[v] * PER_AREA / (l * l);
            }
        }
        return sum;
    }

    /**
     * Each vertex's largest normal curvature, estimated as the largest change of the vertex
     * normal per unit length along its edges (along a principal direction, the change of the
     * normal is the curvature); {@code area} receives a third of each vertex's triangles' area.
     */
    private double[] curvature(double[] area) {
        int slots = mesh.vertexSlots();
        double[] p = mesh.positionArray();
        double[] normal = new double[3 * slots];
        double[] cross = new double[3];
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            mesh.faceCross(f, p, cross);
            double a = Vec3.length(cross) / 6;
            int h = mesh.faceHalfEdge(f);
            for (int k = 0; k < 3; k++, h = mesh.next(h)) {
                int v = mesh.origin(h);
                area[v] += a;
                normal[3 * v] += cross[0];
                normal[3 * v + 1] += cross[1];
                normal[3 * v + 2] += cross[2];
            }
        }
        for (int v = 0; v < slots; v++) {
            double len = Vec3.length(normal, 3 * v);
            if (len > 0) {
                normal[3 * v] /= len;
                normal[3 * v + 1] /= len;
                normal[3 * v + 2] /= len;
            }
        }
        double[] kappa = new double[slots];
        for (int e = 0; e < mesh.halfEdgeSlots() / 2; e++) {
            int h = 2 * e;
            if (mesh.isHalfEdgeDeleted(h)) {
                continue;
            }
            int a = mesh.origin(h), b = mesh.target(h);
            double d = Vec3.distance(p, 3 * a, 3 * b);
            double dn = Vec3.distance(normal, 3 * a, 3 * b);
            if (d > 0) {
                double k = dn / d;
                kappa[a] = Math.max(kappa[a], k);
                kappa[b] = Math.max(kappa[b], k);
            }
        }
        return kappa;
    }

    /**
     * Two rounds of averaging each vertex's curvature with its neighbours' mean: the surface the
     * remesher projects onto has ribs a few edges apart, whose curvature is noise to the size
     * field, while a thin limb's curvature spans many vertices.
     */
    private double[] smoothed(double[] kappa) {
        int slots = mesh.vertexSlots();
        double[] k = kappa;
        for (int round = 0; round < 2; round++) {
            double[] next = new double[slots];
            for (int v = 0; v < slots; v++) {
                if (mesh.isVertexDeleted(v)) {
                    continue;
                }
                double sum = 0;
                int n = 0;
                int h0 = mesh.halfEdge(v), h = h0;
                do {
                    sum += k[mesh.target(h)];
                    n++;
                    h = mesh.rotate(h);
                } while (h != h0);
                next[v] = (k[v] + sum / n) / 2;
            }
            k = next;
        }
        return k;
    }

    /**
     * Lowers each length to at most a neighbour's plus {@link #GRADATION} times their distance,
     * until nothing changes (a few sweeps: each one carries a short length one more ring out).
     */
    private void grade(double[] size) {
        double[] p = mesh.positionArray();
        for (int sweep = 0; sweep < 20; sweep++) {
            boolean changed = false;
            for (int e = 0; e < mesh.halfEdgeSlots() / 2; e++) {
                int h = 2 * e;
                if (mesh.isHalfEdgeDeleted(h)) {
                    continue;
                }
                int a = mesh.origin(h), b = mesh.target(h);
                double d = Vec3.distance(p, 3 * a, 3 * b);
                double limit = GRADATION * d;
                if (size[a] > size[b] + limit) {
                    size[a] = size[b] + limit;
                    changed = true;
                } else if (size[b] > size[a] + limit) {
                    size[b] = size[a] + limit;
                    changed = true;
                }
            }
            if (!changed) {
                return;
            }
        }
    }

    private static double clamp(double v, double lo, double hi) {
        return v < lo ? lo : v > hi ? hi : v;
    }
}
