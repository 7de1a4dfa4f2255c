package org.teddyx.geometry.remesh;

import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * Light fairing that keeps the figure's volume and silhouette: Taubin's lambda/mu smoothing
 * (Taubin 1995, "A signal processing approach to fair surface design": a shrinking step with the
 * uniform Laplacian, then an inflating one, which damps the short waves of ribs and ripples while
 * leaving the long ones of the shape), the rim held still, then every other vertex moved along its
 * normal by the one distance that gives back the volume the figure had.
 */
final class VolumeFairing {
    static final double LAMBDA = 0.5;
    static final double MU = -0.53;

    private VolumeFairing() {}

    /** {@code steps} lambda/mu pairs on the vertices not on {@code rim}, then the volume set back to {@code volume}. */
    static void fair(HalfEdgeMesh mesh, boolean[] rim, int steps, double volume) {
        if (steps == 0) {
            return;
        }
        for (int s = 0; s < steps; s++) {
            laplacianStep(mesh, rim, LAMBDA);
            laplacianStep(mesh, rim, MU);
        }
        restoreVolume(mesh, rim, volume);
    }

    private static void laplacianStep(HalfEdgeMesh mesh, boolean[] rim, double factor) {
        int slots = mesh.vertexSlots();
        double[] p = mesh.copyPositions();
        double[] out = p.clone();
        for (int v = 0; v < slots; v++) {
            if (mesh.isVertexDeleted(v) || rim[v]) {
                continue;
            }
            double sx = 0, sy = 0, sz = 0;
            int n = 0;
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                int w = mesh.target(h);
                sx += p[3 * w];
                sy += p[3 * w + 1];
                sz += p[3 * w + 2];
                n++;
                h = mesh.rotate(h);
            } while (h != h0);
            out[3 * v] += factor * (sx / n - p[3 * v]);
            out[3 * v + 1] += factor * (sy / n - p[3 * v + 1]);
            out[3 * v + 2] += factor * (sz / n - p[3 * v + 2]);
        }
        mesh.setPositions(out);
    }

    /**
     * Moves the free vertices along their area-weighted normals by (V0 - V) / A, A the area
     * around them: to first order the volume gained is that distance times the area swept.
     */
    private static void restoreVolume(HalfEdgeMesh mesh, boolean[] rim, double volume) {
        int slots = mesh.vertexSlots();
        double[] p = mesh.copyPositions();
        double[] normal = new double[3 * slots];
        double[] cross = new double[3];
        double now = 0, freeArea = 0;
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (mesh.isFaceDeleted(f)) {
                continue;
            }
            mesh.faceCross(f, p, cross);
            int h = mesh.faceHalfEdge(f);
            int a = mesh.origin(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
            now += (p[3 * a] * (p[3 * b + 1] * p[3 * c + 2] - p[3 * b + 2] * p[3 * c + 1])
                    - p[3 * a + 1] * (p[3 * b] * p[3 * c + 2] - p[3 * b + 2] * p[3 * c])
                    + p[3 * a + 2] * (p[3 * b] * p[3 * c + 1] - p[3 * b + 1] * p[3 * c])) / 6;
            double area = Math.sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]) / 2;
            for (int v : new int[] {a, b, c}) {
                for (int k = 0; k < 3; k++) {
                    normal[3 * v + k] += cross[k];
                }
                if (!rim[v]) {
                    freeArea += area / 3;
                }
            }
        }
        if (!(freeArea > 0)) {
            return;
        }
        double offset = (volume - now) / freeArea;
        for (int v = 0; v < slots; v++) {
            if (mesh.isVertexDeleted(v) || rim[v]) {
                continue;
            }
            double len = Math.sqrt(normal[3 * v] * normal[3 * v] + normal[3 * v + 1] * normal[3 * v + 1] + normal[3 * v + 2] * normal[3 * v + 2]);
            if (len > 0) {
                for (int k = 0; k < 3; k++) {
                    p[3 * v + k] += offset * normal[3 * v + k] / len;
                }
            }
        }
        mesh.setPositions(p);
    }
}
