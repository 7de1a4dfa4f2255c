package org.teddyx.feel;

import org.teddyx.mesh.RayCrossing;
import org.teddyx.mesh.TriangleMesh;

/** The first crossing of a ray with a mesh, by brute force over its triangles (Moeller and Trumbore, 1997). */
final class Raycast {
    private Raycast() {}

    /**
     * The distance along unit direction {@code d} from {@code o} to the nearest triangle the ray
     * crosses (mesh units), or {@code NaN} when it crosses none.
     */
    static double firstHit(TriangleMesh mesh, double[] o, double[] d) {
        double best = Double.NaN;
        for (int t = 0; t < mesh.triangleCount(); t++) {
            double dist = RayCrossing.along(mesh, t, o[0], o[1], o[2], d);
            if (dist > 0 && !(dist >= best)) {
                best = dist;
            }
        }
        return best;
    }
}
