package org.teddyx.geometry.refine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.refine.Figures.Figure;
import org.teddyx.testing.TestFigures;

class SurfaceNormalsTest {

    static List<Figure> all() {
        return Figures.all();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("all")
    void computedOnDemandOrAllAtOnceTheNormalsAreTheSameBitForBit(Figure figure) {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(figure.mesh());
        SharpEdges sharp = SharpEdges.detect(mesh, SharpEdges.THESIS_ANGLE);
        double[] xyz = mesh.copyPositions();
        SurfaceNormals all = SurfaceNormals.of(mesh, xyz, sharp), lazy = SurfaceNormals.lazy();
        lazy.reset(mesh, xyz, sharp);
        double[] a = new double[3], b = new double[3];
        // Vertices first on the lazy side, so that their triangles are computed on the way.
        for (int v = mesh.vertexSlots() - 1; v >= 0; v--) {
            assertEquals(all.vertex(v, a, 0), lazy.vertex(v, b, 0), "vertex " + v);
            assertArrayEquals(a, b, 0, "vertex " + v);
        }
        for (int f = 0; f < mesh.faceSlots(); f++) {
            all.face(f, a, 0);
            lazy.face(f, b, 0);
            assertArrayEquals(a, b, 0, "triangle " + f);
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("all")
    void aVertexHasOneTotalVectorExactlyWhenItIsOnNoSharpEdge(Figure figure) {
        // The oracle: the gathering's own side normal, summed from every triangle of the vertex.
        HalfEdgeMesh mesh = HalfEdgeMesh.of(figure.mesh());
        SharpEdges sharp = SharpEdges.detect(mesh, SharpEdges.THESIS_ANGLE);
        double[] xyz = mesh.copyPositions();
        SurfaceNormals normals = SurfaceNormals.of(mesh, xyz, sharp);
        NeighbourGathering gathering = new NeighbourGathering(10);
        double[] cached = new double[3], summed = new double[3];
        for (int v = 0; v < mesh.vertexSlots(); v++) {
            boolean onSharpEdge = false;
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                onSharpEdge |= sharp.isSharp(h);
                h = mesh.rotate(h);
            } while (h != h0);
            assertEquals(!onSharpEdge, normals.vertex(v, cached, 0), "vertex " + v);
            if (!onSharpEdge) {
                do {
                    gathering.sideNormal(mesh, xyz, null, sharp, v, mesh.face(h), summed, 0);
                    assertArrayEquals(summed, cached, 1e-15, "vertex " + v + " from triangle " + mesh.face(h));
                    h = mesh.rotate(h);
                } while (h != h0);
            }
        }
    }

    @Test
    void aResetForgetsTheNormalsOfTheOldPositions() {
        HalfEdgeMesh mesh = HalfEdgeMesh.of(TestFigures.cubeSphere(4));
        SharpEdges sharp = SharpEdges.none(mesh);
        double[] xyz = mesh.positionArray();
        SurfaceNormals lazy = SurfaceNormals.lazy();
        lazy.reset(mesh, xyz, sharp);
        double[] before = new double[3], after = new double[3], expected = new double[3];
        int v = 7;
        assertTrue(lazy.vertex(v, before, 0));
        mesh.setPosition(v, 1.3 * mesh.x(v), 1.3 * mesh.y(v), 0.7 * mesh.z(v));
        lazy.vertex(v, after, 0);
        assertArrayEquals(before, after, 0, "kept until reset");
        lazy.reset(mesh, xyz, sharp);
        lazy.vertex(v, after, 0);
        SurfaceNormals.of(mesh, mesh.copyPositions(), sharp).vertex(v, expected, 0);
        assertArrayEquals(expected, after, 0);
        assertFalse(expected[0] == before[0] && expected[1] == before[1] && expected[2] == before[2],
                "the vertex's normal did not turn");
    }
}
