package org.teddyx.geometry.joining;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.remesh.Grading;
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
    /** The most triangles a joined figure may have (a stroke's figure has at most as many). */
    static final int BUDGET = 15_000;
    /** How many times the length is made longer to meet the budget. */
    static final int BUDGET_RETRIES = 3;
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
        double[] figureDistance = a.clone();
        SmoothUnion.into(a, b, blend);
        TriangleMesh surface = MarchingTetrahedra.extract(grid, a);
        // The remeshed union lies on each part's own surface away from the seam, and on the
        // extraction only where both are near: the grid blurs what is finer than its step (a
        // graded figure's thin tip), and the parts' own triangles are the figure as it was.
        double near = blend + 2 * h;
        TriangleMesh target = merge(new TriangleMesh[] {figure, part, surface},
                new int[][] {kept(figure, grid, b, near), kept(part, grid, figureDistance, near), keptNearBoth(surface, grid, figureDistance, b, near)});
        Grading grading = Grading.of(edge, figure, part);
        TriangleMesh remeshed = IsotropicRemesher.remeshWithoutRim(surface, target, RemeshOptions.DEFAULT.withEdgeLength(edge), grading);
        // A graded part's fine tips add triangles to the union's count: over the budget, the
        // length is made longer in proportion, a few times at most.
        for (int retry = 0; retry < BUDGET_RETRIES && remeshed.triangleCount() > BUDGET; retry++) {
            edge *= Math.sqrt((double) remeshed.triangleCount() / TARGET_TRIANGLES);
            grading = Grading.of(edge, figure, part);
            remeshed = IsotropicRemesher.remeshWithoutRim(surface, target, RemeshOptions.DEFAULT.withEdgeLength(edge), grading);
        }
        if (figure.hasColors() || part.hasColors()) {
            remeshed = NearestColors.paint(remeshed, figure, part);
        }
        return new Join(remeshed, 0, h, grid.points(), surface.triangleCount());
    }

    /** The triangles of {@code m} whose corners all lie at least {@code near} outside the other part (its distances {@code other}). */
    private static int[] kept(TriangleMesh m, SampleGrid grid, double[] other, double near) {
        boolean[] far = new boolean[m.vertexCount()];
        for (int v = 0; v < far.length; v++) {
            far[v] = sample(grid, other, m.x(v), m.y(v), m.z(v)) >= near;
        }
        return trianglesWith(m.triangles(), far, true);
    }

    /** The triangles of the extraction {@code m} with a corner within {@code near} of both parts. */
    private static int[] keptNearBoth(TriangleMesh m, SampleGrid grid, double[] a, double[] b, double near) {
        boolean[] seam = new boolean[m.vertexCount()];
        for (int v = 0; v < seam.length; v++) {
            seam[v] = Math.abs(sample(grid, a, m.x(v), m.y(v), m.z(v))) < near && Math.abs(sample(grid, b, m.x(v), m.y(v), m.z(v))) < near;
        }
        return trianglesWith(m.triangles(), seam, false);
    }

    /** The triangles of {@code t} with every corner {@code flagged} ({@code every}), or with any. */
    private static int[] trianglesWith(int[] t, boolean[] flagged, boolean every) {
        int[] out = new int[t.length];
        int k = 0;
        for (int i = 0; i < t.length; i += 3) {
            boolean a = flagged[t[i]], b = flagged[t[i + 1]], c = flagged[t[i + 2]];
            if (every ? a && b && c : a || b || c) {
                System.arraycopy(t, i, out, k, 3);
                k += 3;
            }
        }
        return java.util.Arrays.copyOf(out, k);
    }

    /** One soup of the chosen triangles of each mesh. */
    private static TriangleMesh merge(TriangleMesh[] meshes, int[][] chosen) {
        int vertices = 0, corners = 0;
        for (int m = 0; m < meshes.length; m++) {
            vertices += meshes[m].vertexCount();
            corners += chosen[m].length;
        }
        double[] p = new double[3 * vertices];
        int[] t = new int[corners];
        int v0 = 0, c0 = 0;
        for (int m = 0; m < meshes.length; m++) {
            System.arraycopy(meshes[m].positions(), 0, p, 3 * v0, 3 * meshes[m].vertexCount());
            for (int c = 0; c < chosen[m].length; c++) {
                t[c0 + c] = chosen[m][c] + v0;
            }
            v0 += meshes[m].vertexCount();
            c0 += chosen[m].length;
        }
        return new TriangleMesh(p, t);
    }

    /** {@code values} on {@code grid} at (x, y, z), trilinear; the nearest side's value beyond the grid. */
    static double sample(SampleGrid grid, double[] values, double x, double y, double z) {
        double u = clamp((x - grid.x0()) / grid.h(), grid.nx() - 1), v = clamp((y - grid.y0()) / grid.h(), grid.ny() - 1),
                w = clamp((z - grid.z0()) / grid.h(), grid.nz() - 1);
        int i = Math.min((int) u, grid.nx() - 2), j = Math.min((int) v, grid.ny() - 2), k = Math.min((int) w, grid.nz() - 2);
        double fu = u - i, fv = v - j, fw = w - k, sum = 0;
        for (int c = 0; c < 8; c++) {
            int di = c & 1, dj = c >> 1 & 1, dk = c >> 2 & 1;
            double weight = (di == 1 ? fu : 1 - fu) * (dj == 1 ? fv : 1 - fv) * (dk == 1 ? fw : 1 - fw);
            sum += weight * values[grid.index(i + di, j + dj, k + dk)];
        }
        return sum;
    }

    private static double clamp(double u, int max) {
        return Math.max(0, Math.min(max, u));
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
