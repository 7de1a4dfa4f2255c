package org.teddyx.geometry.extrusion;

import org.teddyx.geometry.remesh.SeamRemesher;
import org.teddyx.mesh.TriangleMesh;

/**
 * The extruded figure numbered as {@link Extruded} promises after its joint was remeshed: the
 * figure's vertices first in their order, then the new part's (those that are or were split
 * from the swept part's), and the triangles with a corner on the part last. A painted figure's
 * part is one colour, the rim's mean; the figure's vertices keep theirs, or the blend of their
 * edge's where the remeshing split one.
 */
final class PartLast {
    private PartLast() {}

    /**
     * @param firstPartVertex the first of the swept part's vertices in the mesh before remeshing
     * @param partColor the part's colour, or -1 when the figure is not painted
     */
    static Extruded of(SeamRemesher.Remeshed blended, int firstPartVertex, int rimVertices, double reach, int partColor) {
        TriangleMesh m = blended.mesh();
        int n = m.vertexCount();
        int[] order = new int[n], renumber = new int[n];
        int k = 0;
        for (int pass = 0; pass < 2; pass++) {
            for (int v = 0; v < n; v++) {
                if ((blended.source()[v] >= firstPartVertex) == (pass == 1)) {
                    renumber[v] = k;
                    order[k++] = v;
                }
            }
        }
        int figureVertices = 0;
        while (figureVertices < n && blended.source()[order[figureVertices]] < firstPartVertex) {
            figureVertices++;
        }
        double[] p = new double[3 * n];
        int[] colors = m.hasColors() ? new int[n] : null;
        for (int i = 0; i < n; i++) {
            int v = order[i];
            p[3 * i] = m.x(v);
            p[3 * i + 1] = m.y(v);
            p[3 * i + 2] = m.z(v);
            if (colors != null) {
                colors[i] = i >= figureVertices ? partColor : m.color(v);
            }
        }
        int[] t = m.triangles(), out = new int[t.length];
        int at = 0;
        int partTriangles = 0;
        for (int pass = 0; pass < 2; pass++) {
            for (int f = 0; f < t.length; f += 3) {
                boolean onPart = renumber[t[f]] >= figureVertices || renumber[t[f + 1]] >= figureVertices
                        || renumber[t[f + 2]] >= figureVertices;
                if (onPart == (pass == 1)) {
                    for (int c = 0; c < 3; c++) {
                        out[at++] = renumber[t[f + c]];
                    }
                    partTriangles += onPart ? 1 : 0;
                }
            }
        }
        TriangleMesh result = colors == null ? new TriangleMesh(p, out) : new TriangleMesh(p, out, colors);
        return new Extruded(result, rimVertices, n - figureVertices, partTriangles, reach);
    }

}
