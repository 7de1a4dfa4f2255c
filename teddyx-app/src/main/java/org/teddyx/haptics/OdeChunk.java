package org.teddyx.haptics;

import java.util.Arrays;
import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;
import org.teddyx.mesh.TriangleMesh;

/**
 * A few nearby triangles of a mesh as one small ode4j trimesh, with the floats it was built from
 * kept beside it: the vertices in ode4j's frame and the corners, packed by the chunk, so that
 * {@link ForceShapingFaces} reads the triangles near the cursor from one short run of memory (the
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
 * @param cone the cone of the triangles' face normals: unit axis x y z, then the cosine and sine
 *     of its half-angle (rounded up), so a whole chunk can be found within or beyond an angle of a
 *     direction at once
 */
record OdeChunk(DTriMesh geom, float[] vertices, int[] corners, int[] triangles, float[] spheres, float[] planes, double[] cone) {

    /** The cone around the normals of {@code planes}; a half-angle of pi when they have no clear axis. */
    private static double[] cone(float[] planes) {
        int n = planes.length / 12;
        double ax = 0, ay = 0, az = 0;
        for (int i = 0; i < n; i++) {
            ax += planes[12 * i];
            ay += planes[12 * i + 1];
            az += planes[12 * i + 2];
        }
        double len = Math.sqrt(ax * ax + ay * ay + az * az);
        if (!(len > 1e-9 * n)) {
            return new double[] {1, 0, 0, -1, 0};
        }
        ax /= len;
        ay /= len;
        az /= len;
        double half = 0;
        for (int i = 0; i < n; i++) {
            double nx = planes[12 * i], ny = planes[12 * i + 1], nz = planes[12 * i + 2];
            if (nx == 0 && ny == 0 && nz == 0) {
                continue;
            }
            double dot = (ax * nx + ay * ny + az * nz) / Math.sqrt(nx * nx + ny * ny + nz * nz);
            half = Math.max(half, Math.acos(Math.max(-1, Math.min(1, dot))));
        }
        half = Math.min(Math.PI, half + 1e-6);
        return new double[] {ax, ay, az, Math.cos(half), Math.sin(half)};
    }

    /** Whether triangle {@code i}'s bounding sphere meets the sphere of radius {@code r} at (x, y, z), ode4j's frame. */
    boolean mayTouch(int i, double x, double y, double z, double r) {
        double dx = spheres[4 * i] - x, dy = spheres[4 * i + 1] - y, dz = spheres[4 * i + 2] - z, reach = r + spheres[4 * i + 3];
        return dx * dx + dy * dy + dz * dz <= reach * reach;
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
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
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
                double ml = Math.sqrt(mx * mx + my * my + mz * mz);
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
                r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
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
    static final class Builder {
        private int[] local = new int[0];
        private int[] used = new int[0];

        /**
         * The chunk of {@code triangles[0, count)} of {@code mesh} in ode4j frame {@code frame}
         * (origin xyz, scale: see {@link CollisionModel#odeFrame}); {@code faceOfKey} null: the
         * triangles are faces, otherwise keys whose faces are {@code faceOfKey[key]}.
         */
        OdeChunk build(TriangleMesh mesh, double[] frame, int[] triangles, int count, int[] faceOfKey) {
            if (local.length < mesh.vertexCount()) {
                local = new int[Math.max(mesh.vertexCount(), 2 * local.length)];
                Arrays.fill(local, -1);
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
            return new OdeChunk(geom, positions, corners, Arrays.copyOf(triangles, count), spheres(positions, corners), planes,
                    cone(planes));
        }
    }
}
