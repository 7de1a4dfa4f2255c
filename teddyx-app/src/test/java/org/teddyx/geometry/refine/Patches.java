package org.teddyx.geometry.refine;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;

/**
 * The patches refinement fits its quadrics to, gathered as {@code VertexUpdate} gathers them:
 * the whole fan of a vertex with no sharp edge, each side of a crease vertex, when it has the
 * five points besides the vertex that refinement asks for.
 */
final class Patches {
    private Patches() {}

    /** A patch: the vertex first, then its gathered points, with their summed normals. */
    record Patch(int vertex, double[] points, double[] normals, int count) {}

    static List<Patch> of(HalfEdgeMesh mesh, SharpEdges sharp) {
        double[] xyz = mesh.copyPositions();
        NeighbourGathering g = new NeighbourGathering(RefineOptions.defaults().minimumNeighbours());
        List<Patch> out = new ArrayList<>();
        for (int v = 0; v < mesh.vertexSlots(); v++) {
            List<Integer> cuts = new ArrayList<>();
            int h0 = mesh.halfEdge(v), e = h0;
            do {
                if (sharp.isSharp(e)) {
                    cuts.add(e);
                }
                e = mesh.rotate(e);
            } while (e != h0);
            List<int[]> sectors = new ArrayList<>();
            if (cuts.isEmpty()) {
                sectors.add(new int[] {h0, h0});
            } else if (cuts.size() == 2) {
                sectors.add(new int[] {cuts.get(0), cuts.get(1)});
                sectors.add(new int[] {cuts.get(1), cuts.get(0)});
            }
            for (int[] s : sectors) {
                g.gather(mesh, xyz, null, sharp, v, s[0], s[1]);
                if (g.count() < 5) {
                    continue;
                }
                int n = g.count() + 1;
                double[] p = new double[3 * n], nn = new double[3 * n];
                System.arraycopy(xyz, 3 * v, p, 0, 3);
                g.sideNormal(mesh, xyz, null, sharp, v, mesh.face(s[0]), nn, 0);
                for (int i = 0; i < g.count(); i++) {
                    System.arraycopy(xyz, 3 * g.point(i), p, 3 * (i + 1), 3);
                    System.arraycopy(g.normals(), 3 * i, nn, 3 * (i + 1), 3);
                }
                out.add(new Patch(v, p, nn, n));
            }
        }
        return out;
    }
}
