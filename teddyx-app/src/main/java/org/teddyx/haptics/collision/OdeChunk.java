package org.teddyx.haptics.collision;

import java.util.Arrays;
import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * A few nearby triangles of a mesh as one small ode4j trimesh, with the floats it was built from
 * kept beside it: the vertices in ode4j's frame and the corners, packed by the chunk, so that
 * {@code haptics.ForceShapingFaces} reads the triangles near the cursor from one short run of memory (the
 * very floats GIMPACT computes with) instead of from corners scattered through the mesh.
 *
 * @param geom the ode4j trimesh
 * @param vertices its vertices, x y z each, in ode4j's frame
 * @param corners its triangles' corners, three indices into {@code vertices} each
 * @param triangles per triangle, its face of the mesh, or its key when the model maps keys to faces
 * @param spheres per triangle, a bounding sphere in ode4j's frame (centre x y z, radius): the
 *     cheap first test of whether the cursor can touch it
 * @param planes per triangle, twelve floats: its unit face normal, then the unit outward normals
 *     of its edge planes (edge direction cross face normal) for the edges from corner 0, 1 and 2,
 *     as GIMPACT builds them; all zero for a degenerate triangle
 * @param subStart the chunk's triangles in runs of at most {@link #RUN} spatially close ones (the
 *     order above is theirs): run {@code k} is {@code [subStart[k], subStart[k + 1])}
 * @param subSpheres per run, a bounding sphere in ode4j's frame (centre x y z, radius)
 * @param subCones per run, the cone of its face normals: unit axis x y z, then the cosine and
 *     sine of its half-angle (rounded up), so that a whole run can be found within or beyond an
 *     angle of a direction at once
 * @param subSlabs per run, how far its corners lie at most from the plane through its sphere's
 *     centre across its cone's axis (rounded up): a nearly flat patch is a thin slab, which bounds
 *     how near the cursor's centre can come to it far better than its sphere does
 * @param bounds the same three for the whole chunk ({@link ChunkBounds}), which its model keeps
 *     beside those of its other chunks
 */
public record OdeChunk(DTriMesh geom, float[] vertices, int[] corners, int[] triangles, float[] spheres, float[] planes, int[] subStart,
        float[] subSpheres, double[] subCones, float[] subSlabs, double[] bounds) {
    /** Triangles per run at most: a patch small enough that its normals span a few degrees. */
    public static final int RUN = 16;

    /** Runs in the chunk. */
    public int runs() {
        return subStart.length - 1;
    }

    /**
     * The cone around the normals of triangles {@code [lo, hi)} of {@code planes}, written at
     * {@code out[at..at + 5)}; a half-angle of pi when they have no clear axis.
     */
    static void cone(float[] planes, int lo, int hi, double[] out, int at) {
        double ax = 0, ay = 0, az = 0;
        for (int i = lo; i < hi; i++) {
            ax += planes[12 * i];
            ay += planes[12 * i + 1];
            az += planes[12 * i + 2];
        }
        double len = Vec3.length(ax, ay, az);
        if (!(len > 1e-9 * (hi - lo))) {
            out[at] = 1;
            out[at + 1] = out[at + 2] = out[at + 4] = 0;
            out[at + 3] = -1;
            return;
        }
        ax /= len;
        ay /= len;
        az /= len;
        double half = 0;
        for (int i = lo; i < hi; i++) {
            double nx = planes[12 * i], ny = planes[12 * i + 1], nz = planes[12 * i + 2];
            if (nx == 0 && ny == 0 && nz == 0) {
                continue;
            }
            double dot = Vec3.dot(ax, ay, az, nx, ny, nz) / Vec3.length(nx, ny, nz);
            half = Math.max(half, Math.acos(Math.max(-1, Math.min(1, dot))));
        }
        half = Math.min(Math.PI, half + 1e-6);
        out[at] = ax;
        out[at + 1] = ay;
        out[at + 2] = az;
        out[at + 3] = Math.cos(half);
        out[at + 4] = Math.sin(half);
    }

    /** A bounding sphere of the triangle spheres {@code [lo, hi)}, written at {@code out[4 * run..]}, rounded up. */
    private static void runSphere(float[] spheres, int lo, int hi, float[] out, int run) {
        double cx = 0, cy = 0, cz = 0;
        for (int i = lo; i < hi; i++) {
            cx += spheres[4 * i];
            cy += spheres[4 * i + 1];
            cz += spheres[4 * i + 2];
        }
        int n = hi - lo;
        float fx = (float) (cx / n), fy = (float) (cy / n), fz = (float) (cz / n);
        double radius = 0;
        for (int i = lo; i < hi; i++) {
            double dx = spheres[4 * i] - fx, dy = spheres[4 * i + 1] - fy, dz = spheres[4 * i + 2] - fz;
            radius = Math.max(radius, Vec3.length(dx, dy, dz) + spheres[4 * i + 3]);
        }
        out[4 * run] = fx;
        out[4 * run + 1] = fy;
        out[4 * run + 2] = fz;
        out[4 * run + 3] = Math.nextUp((float) (radius + Math.ulp((float) radius)));
    }

    /** The face and edge plane normals of the triangles (see {@link #planes()}). */
    private static float[] planes(float[] v, int[] corners) {
        int n = corners.length / 3;
        float[] p = new float[12 * n];
        double[] x = new double[9];
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < 3; c++) {
                int k = 3 * corners[3 * i + c];
                x[3 * c] = v[k];
                x[3 * c + 1] = v[k + 1];
                x[3 * c + 2] = v[k + 2];
            }
            double ux = x[3] - x[0], uy = x[4] - x[1], uz = x[5] - x[2], wx = x[6] - x[0], wy = x[7] - x[1], wz = x[8] - x[2];
            double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
            double len = Vec3.length(nx, ny, nz);
            if (len == 0) {
                continue;
            }
            nx /= len;
            ny /= len;
            nz /= len;
            p[12 * i] = (float) nx;
            p[12 * i + 1] = (float) ny;
            p[12 * i + 2] = (float) nz;
            for (int e = 0; e < 3; e++) {
                int from = 3 * e, to = 3 * ((e + 1) % 3);
                double dx = x[to] - x[from], dy = x[to + 1] - x[from + 1], dz = x[to + 2] - x[from + 2];
                double mx = dy * nz - dz * ny, my = dz * nx - dx * nz, mz = dx * ny - dy * nx;
                double ml = Vec3.length(mx, my, mz);
                p[12 * i + 3 + 3 * e] = (float) (mx / ml);
                p[12 * i + 4 + 3 * e] = (float) (my / ml);
                p[12 * i + 5 + 3 * e] = (float) (mz / ml);
            }
        }
        return p;
    }

    /**
     * Bounding spheres of the triangles: the centroid, rounded to float, and the farthest corner's
     * distance from it, rounded up past float rounding so that no touching triangle is culled.
     */
    private static float[] spheres(float[] v, int[] corners) {
        int n = corners.length / 3;
        float[] s = new float[4 * n];
        for (int i = 0; i < n; i++) {
            double cx = 0, cy = 0, cz = 0;
            for (int c = 0; c < 3; c++) {
                int k = 3 * corners[3 * i + c];
                cx += v[k] / 3.0;
                cy += v[k + 1] / 3.0;
                cz += v[k + 2] / 3.0;
            }
            float fx = (float) cx, fy = (float) cy, fz = (float) cz;
            double r2 = 0;
            for (int c = 0; c < 3; c++) {
                int k = 3 * corners[3 * i + c];
                double dx = v[k] - fx, dy = v[k + 1] - fy, dz = v[k + 2] - fz;
                r2 = Math.max(r2, Vec3.lengthSquared(dx, dy, dz));
            }
            double radius = Math.sqrt(r2);
            s[4 * i] = fx;
            s[4 * i + 1] = fy;
            s[4 * i + 2] = fz;
            s[4 * i + 3] = Math.nextUp((float) (radius + Math.ulp((float) radius)));
        }
        return s;
    }

    /** Builds chunks; keeps a vertex map the size of the largest mesh met, so a refit allocates no more than its chunks. */
    public static final class Builder {
        private int[] local = new int[0];
        private int[] used = new int[0];

        /**
         * The chunk of {@code triangles[0, count)} of {@code mesh} in ode4j frame {@code frame}
         * (origin xyz, scale: see {@link CollisionModel#odeFrame}); {@code faceOfKey} null: the
         * triangles are faces, otherwise keys whose faces are {@code faceOfKey[key]}.
         */
        public OdeChunk build(TriangleMesh mesh, double[] frame, int[] given, int count, int[] faceOfKey) {
            if (local.length < mesh.vertexCount()) {
                local = new int[Math.max(mesh.vertexCount(), 2 * local.length)];
                Arrays.fill(local, -1);
            }
            // Runs of spatially close triangles: median splits of the centroids, as the chunks are.
            double[] centroid = new double[3 * count];
            int[] order = new int[count];
            for (int i = 0; i < count; i++) {
                order[i] = i;
                mesh.centroid(faceOfKey == null ? given[i] : faceOfKey[given[i]], centroid, 3 * i);
            }
            int[] subStart = new int[count / RUN * 2 + 3];
            int runs = split(centroid, order, 0, count, subStart, 0);
            subStart = Arrays.copyOf(subStart, runs + 1);
            subStart[runs] = count;
            int[] triangles = new int[count];
            for (int i = 0; i < count; i++) {
                triangles[i] = given[order[i]];
            }
            int[] corners = new int[3 * count];
            if (used.length < 3 * count) {
                used = new int[3 * count];
            }
            int vertices = 0;
            for (int i = 0; i < count; i++) {
                int t = faceOfKey == null ? triangles[i] : faceOfKey[triangles[i]];
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(t, c);
                    if (local[v] < 0) {
                        local[v] = vertices;
                        used[vertices++] = v;
                    }
                    corners[3 * i + c] = local[v];
                }
            }
            float[] positions = CollisionModel.odePositions(mesh, frame, used, vertices);
            for (int i = 0; i < vertices; i++) {
                local[used[i]] = -1;
            }
            DTriMeshData data = OdeHelper.createTriMeshData();
            data.build(positions, corners);
            DTriMesh geom = OdeHelper.createTriMesh(null, data, null, null, null);
            float[] planes = planes(positions, corners);
            float[] spheres = spheres(positions, corners);
            float[] subSpheres = new float[4 * runs];
            double[] subCones = new double[5 * runs];
            float[] subSlabs = new float[runs];
            for (int k = 0; k < runs; k++) {
                runSphere(spheres, subStart[k], subStart[k + 1], subSpheres, k);
                cone(planes, subStart[k], subStart[k + 1], subCones, 5 * k);
                double slab = 0;
                for (int i = 3 * subStart[k]; i < 3 * subStart[k + 1]; i++) {
                    int w = 3 * corners[i];
                    slab = Math.max(slab, Math.abs(subCones[5 * k] * (positions[w] - subSpheres[4 * k])
                            + subCones[5 * k + 1] * (positions[w + 1] - subSpheres[4 * k + 1])
                            + subCones[5 * k + 2] * (positions[w + 2] - subSpheres[4 * k + 2])));
                }
                subSlabs[k] = Math.nextUp((float) (slab * (1 + 1e-6) + 1e-6 * subSpheres[4 * k + 3]));
            }
            return new OdeChunk(geom, positions, corners, triangles, spheres, planes, subStart, subSpheres, subCones, subSlabs,
                    ChunkBounds.of(positions, corners, planes));
        }

        /** Splits {@code order[lo, hi)} into runs of at most {@link #RUN}, writing their starts from {@code runs}; returns the runs so far. */
        private static int split(double[] centroid, int[] order, int lo, int hi, int[] starts, int runs) {
            if (hi - lo <= RUN) {
                starts[runs] = lo;
                return runs + 1;
            }
            int axis = MedianSplit.longestAxis(centroid, order, lo, hi);
            int mid = (lo + hi) >>> 1;
            MedianSplit.select(centroid, order, axis, lo, hi - 1, mid);
            return split(centroid, order, mid, hi, starts, split(centroid, order, lo, mid, starts, runs));
        }
    }
}
