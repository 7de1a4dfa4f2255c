package org.teddyx.geometry.joining;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.remesh.IsotropicRemesher;
import org.teddyx.geometry.remesh.RemeshOptions;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * A new part joined to a figure (Monster Mash, Dvorožňák et al. 2020): the part is moved in z to
 * the depth asked for ({@link PartPlacement}), and the two become one closed surface, the smooth
 * union of their solids. Each part's signed distance is sampled on one grid near its surface
 * ({@link SignedDistanceGrid}), the two blended by a smooth minimum ({@link SmoothUnion}), the zero
 * surface extracted by {@link MarchingTetrahedra}, which is closed, manifold and free of
 * self-intersections by construction, and evened out by the isotropic remesher.
 *
 * <p>The grid's step is set by the smaller part, so that it is sampled across its thinnest side
 * by {@link #SAMPLES_ACROSS} points, and by the final edge length, which aims at about
 * {@link #TARGET_TRIANGLES} triangles; the grid's size is capped by {@link #MAX_GRID_POINTS}.
 */
public final class Joining {
    /** The triangles the joined figure aims at (a stroke's figure has at most 15,000). */
    static final int TARGET_TRIANGLES = 12_000;
    /** Grid points across the smaller part's thinnest side, at least. */
    static final int SAMPLES_ACROSS = 12;
    /** The grid step is at most this share of the final edge length. */
    static final double STEP_PER_EDGE = 0.75;
    /** The most grid points (two fields of doubles: 64 MB). */
    static final int MAX_GRID_POINTS = 4_000_000;
    /** The default blend radius, as a share of the figure's bounding-box diagonal. */
    public static final double DEFAULT_BLEND = 0.03;

    private final TriangleMesh figure, part;
    private final double blend;

    private Joining(TriangleMesh figure, TriangleMesh part, double blend) {
        this.figure = figure;
        this.part = part;
        this.blend = blend;
    }

    /** The default blend radius for {@code figure}: {@link #DEFAULT_BLEND} of its bounding-box diagonal. */
    public static double defaultBlend(TriangleMesh figure) {
        double[] b = figure.bounds();
        return DEFAULT_BLEND * Vec3.length(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
    }

    /**
     * {@code part} placed at {@code depth} against {@code figure} and joined to it with a seam
     * blended over {@code blend} (0 for a sharp seam), both closed manifolds in one frame.
     *
     * @throws InvalidJoinException when a part is not a closed manifold or the two do not overlap
     */
    public static Join join(TriangleMesh figure, TriangleMesh part, JoinDepth depth, double blend) {
        if (!(blend >= 0) || Double.isInfinite(blend)) {
            throw new IllegalArgumentException("the blend radius must be finite and not negative, not " + blend);
        }
        requireClosed(figure, "the figure");
        requireClosed(part, "the new part");
        double dz = PartPlacement.offset(figure, part, depth);
        double[] moved = part.positions();
        for (int v = 0; v < part.vertexCount(); v++) {
            moved[3 * v + 2] += dz;
        }
        TriangleMesh placed = part.withPositions(moved);
        Join j = new Joining(figure, placed, blend).run();
        return new Join(j.mesh(), dz, j.spacing(), j.gridPoints(), j.extractedTriangles());
    }

    private static void requireClosed(TriangleMesh mesh, String what) {
        try {
            HalfEdgeMesh.of(mesh);
        } catch (NonManifoldMeshException e) {
            throw new InvalidJoinException(what + " is not a closed manifold mesh: " + e.getMessage());
        }
    }

    private Join run() {
        double[] fb = figure.bounds(), pb = part.bounds();
        double[] box = {Math.min(fb[0], pb[0]), Math.min(fb[1], pb[1]), Math.min(fb[2], pb[2]),
            Math.max(fb[3], pb[3]), Math.max(fb[4], pb[4]), Math.max(fb[5], pb[5])};
        boolean partSmaller = MeshQuality.volume(part) <= MeshQuality.volume(figure);
        double[] sb = partSmaller ? pb : fb;
        double thinnest = Math.min(sb[3] - sb[0], Math.min(sb[4] - sb[1], sb[5] - sb[2]));
        double widest = Math.max(sb[3] - sb[0], Math.max(sb[4] - sb[1], sb[5] - sb[2]));
        if (blend > widest / 2) {
            throw new InvalidJoinException(String.format(java.util.Locale.ROOT,
                    "a blend radius of %.4g is more than half the smaller part's size (%.4g); blend over less", blend, widest));
        }
        double edge = Math.sqrt((area(figure) + area(part)) / (Math.sqrt(3) / 4 * TARGET_TRIANGLES));
        double h = Math.min(thinnest / SAMPLES_ACROSS, STEP_PER_EDGE * edge);
        // The band holds the exact distances the blend reads near the zero surface: where the
        // union's value is within a grid step of zero, the nearer part is within a quarter of the
        // radius and a step, and the other matters only within the radius more.
        double band = 1.25 * blend + 2 * h;
        SampleGrid grid = SampleGrid.covering(box, band + h, h);
        while ((long) grid.nx() * grid.ny() * grid.nz() > MAX_GRID_POINTS) {
            h *= 1.1;
            band = 1.25 * blend + 2 * h;
            grid = SampleGrid.covering(box, band + h, h);
        }
        double[] a = SignedDistanceGrid.of(figure, grid, band), b = SignedDistanceGrid.of(part, grid, band);
        boolean overlap = false;
        for (int i = 0; i < a.length && !overlap; i++) {
            overlap = a[i] < 0 && b[i] < 0;
        }
        if (!overlap) {
            throw new InvalidJoinException(String.format(java.util.Locale.ROOT,
                    "the new part (x %.4g..%.4g, y %.4g..%.4g, z %.4g..%.4g) does not overlap the figure (x %.4g..%.4g, y %.4g..%.4g,"
                    + " z %.4g..%.4g); choose another depth or draw over the figure", pb[0], pb[3], pb[1], pb[4], pb[2], pb[5],
                    fb[0], fb[3], fb[1], fb[4], fb[2], fb[5]));
        }
        SmoothUnion.into(a, b, blend);
        TriangleMesh surface = MarchingTetrahedra.extract(grid, a);
        TriangleMesh remeshed = IsotropicRemesher.remeshWithoutRim(surface, RemeshOptions.DEFAULT.withEdgeLength(edge));
        if (figure.hasColors() || part.hasColors()) {
            remeshed = NearestColors.paint(remeshed, figure, part);
        }
        return new Join(remeshed, 0, h, grid.points(), surface.triangleCount());
    }

    private static double area(TriangleMesh m) {
        double sum = 0;
        double[] p = m.positions(), n = new double[3];
        int[] f = m.triangles();
        for (int t = 0; t < f.length; t += 3) {
            int a = 3 * f[t], b = 3 * f[t + 1], c = 3 * f[t + 2];
            Vec3.triangleCross(p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], p[c], p[c + 1], p[c + 2], n);
            sum += Vec3.length(n) / 2;
        }
        return sum;
    }
}
