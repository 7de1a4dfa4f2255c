package org.teddyx.mesh.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.testing.SpecMeshReaders;
import org.teddyx.testing.SpecMeshReaders.Read;
import org.teddyx.testing.TestFigures;

/**
 * Each format as written, read back by {@link SpecMeshReaders} (written from the specifications,
 * not the product's readers) and by the product's own: the counts, the colours, the placement, the
 * orientation (positive signed volume) and watertightness a slicer or Blender relies on.
 */
class MeshExportInteropTest {
    @TempDir
    Path dir;

    /** A sphere of radius 1 about (300, 400, 5), as a sketched figure sits in pixel coordinates, painted by height. */
    private static TriangleMesh paintedFigure() {
        TriangleMesh s = TestFigures.cubeSphere(6);
        double[] p = s.positions();
        int[] rgb = new int[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            rgb[v] = (int) Math.round(127.5 * (1 + p[3 * v + 1])) << 16 | 0x40 << 8 | (v % 256);
            p[3 * v] = 100 * p[3 * v] + 300;
            p[3 * v + 1] = 150 * p[3 * v + 1] + 400;
            p[3 * v + 2] = 50 * p[3 * v + 2] + 5;
        }
        return new TriangleMesh(p, s.triangles(), rgb);
    }

    @Test
    void aPlyReadsBackWithItsCountsColoursAndOutwardWatertightSurface() throws Exception {
        TriangleMesh m = paintedFigure();
        Path f = dir.resolve("figure.ply");
        MeshExport.forFile(f).write(m, null, Map.of("generator", "test"), f);
        Read r = SpecMeshReaders.ply(f);
        assertEquals(m.vertexCount(), r.vertices());
        assertEquals(m.triangleCount(), r.triangles());
        for (int v = 0; v < m.vertexCount(); v++) {
            int c = m.color(v);
            assertArrayEquals(new int[] {c >> 16, (c >> 8) & 0xff, c & 0xff}, new int[] {r.rgb()[3 * v], r.rgb()[3 * v + 1], r.rgb()[3 * v + 2]},
                    "colour of vertex " + v);
        }
        assertEquals(0, SpecMeshReaders.unmatchedEdges(r), "closed and consistently oriented");
        double volume = SpecMeshReaders.signedVolume(r);
        double expected = 4.0 / 3 * Math.PI * 100 * 150 * 50;
        assertTrue(volume > 0.95 * expected && volume < 1.01 * expected, "outward, about the ellipsoid's volume: " + volume);

        TriangleMesh back = PlyReader.read(f);
        assertArrayEquals(m.colors(), back.colors());
        assertEquals(m.triangleCount(), back.triangleCount());
        HalfEdgeMesh.of(back); // the product's own reader gives a closed manifold again
    }

    @Test
    void anExportIsCentredOnTheOriginWithTheSketchUpAsPlusY() throws Exception {
        TriangleMesh m = paintedFigure();
        Path f = dir.resolve("figure.ply");
        MeshExport.forFile(f).write(m, null, Map.of(), f);
        Read r = SpecMeshReaders.ply(f);
        double[] b = SpecMeshReaders.bounds(r);
        for (int k = 0; k < 3; k++) {
            assertEquals(0, (b[k] + b[k + 3]) / 2, 1e-3, "centred on axis " + k);
        }
        assertEquals(200, b[3] - b[0], 1e-3, "the size is kept without --size");
        assertEquals(300, b[4] - b[1], 1e-3);
        // A sketched figure is y up already (the pipeline turns the pad's downward y): centred, not
        // turned, its lowest vertex is the lowest in the file, and it faces the way it did.
        int lowest = 0;
        for (int v = 0; v < m.vertexCount(); v++) {
            if (m.y(v) < m.y(lowest)) {
                lowest = v;
            }
        }
        assertEquals(b[1], r.xyz()[3 * lowest + 1], 1e-3, "y up, as the sketch");
        assertEquals(m.z(lowest) - (m.bounds()[2] + m.bounds()[5]) / 2, r.xyz()[3 * lowest + 2], 1e-3, "not turned about x");
        assertTrue(SpecMeshReaders.signedVolume(r) > 0, "not mirrored: still outward");
    }

    @Test
    void aFigureReadFromAFileStaysInPlaceAndIsScaledAboutItsCentre() throws Exception {
        TriangleMesh m = paintedFigure();
        Path kept = dir.resolve("kept.ply"), scaled = dir.resolve("scaled.ply");
        MeshExport.forFile(kept).fromFile().write(m, null, Map.of(), kept);
        MeshExport.forFile(scaled).fromFile().withSize(30).write(m, null, Map.of(), scaled);
        double[] b0 = m.bounds(), b1 = SpecMeshReaders.bounds(SpecMeshReaders.ply(kept)), b2 = SpecMeshReaders.bounds(SpecMeshReaders.ply(scaled));
        for (int k = 0; k < 6; k++) {
            assertEquals(b0[k], b1[k], 1e-3, "in place, bound " + k);
        }
        for (int k = 0; k < 3; k++) {
            assertEquals((b0[k] + b0[k + 3]) / 2, (b2[k] + b2[k + 3]) / 2, 1e-3, "the centre stays put on axis " + k);
        }
        assertEquals(30, b2[4] - b2[1], 1e-3, "the longest side (y, 300 units) becomes 30");
    }

    @Test
    void anObjKeepsItsOwnCornerNormals_forASketchedFigureAsForAFilesFigure() throws Exception {
        TriangleMesh m = TestFigures.cubeSphere(2);
        float[] normals = new float[9 * m.triangleCount()];
        double[] n = new double[3];
        for (int t = 0; t < m.triangleCount(); t++) {
            m.faceNormal(t, n);
            for (int c = 0; c < 3; c++) {
                for (int k = 0; k < 3; k++) {
                    normals[9 * t + 3 * c + k] = (float) n[k];
                }
            }
        }
        Path kept = dir.resolve("kept.obj"), sketched = dir.resolve("sketched.obj");
        MeshExport.forFile(kept).fromFile().write(m, normals, Map.of(), kept);
        MeshExport.forFile(sketched).write(m, normals, Map.of(), sketched);
        assertArrayEquals(normals, ObjReader.read(kept).cornerNormals());
        // Centring moves a figure without turning it, so its normals stay as they are.
        assertArrayEquals(normals, ObjReader.read(sketched).cornerNormals());
    }

    @Test
    void aBinaryStlHasOutwardFacetNormalsAndTheAskedSizeInMillimetres() throws Exception {
        TriangleMesh m = paintedFigure();
        Path f = dir.resolve("figure.stl");
        MeshExport.forFile(f).withSize(80).write(m, null, Map.of(), f);
        Read r = SpecMeshReaders.stl(f);
        assertEquals(m.triangleCount(), r.triangles());
        assertEquals(m.vertexCount(), r.vertices(), "the corners weld back into the figure's vertices");
        assertEquals(0, SpecMeshReaders.unmatchedEdges(r), "watertight");
        assertTrue(SpecMeshReaders.signedVolume(r) > 0, "outward");
        double[] b = SpecMeshReaders.bounds(r);
        assertEquals(80, Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2])), 1e-4, "the longest side is --size");
        for (int t = 0; t < r.triangles(); t++) {
            // A convex figure about the origin: every outward normal points away from it.
            double cx = 0, cy = 0, cz = 0;
            for (int c = 0; c < 3; c++) {
                int v = r.tri()[3 * t + c];
                cx += r.xyz()[3 * v];
                cy += r.xyz()[3 * v + 1];
                cz += r.xyz()[3 * v + 2];
            }
            float[] n = r.storedNormals();
            double dot = n[3 * t] * cx + n[3 * t + 1] * cy + n[3 * t + 2] * cz;
            assertTrue(dot > 0, "facet " + t + " normal points outward");
            assertEquals(1, Math.sqrt(n[3 * t] * n[3 * t] + n[3 * t + 1] * n[3 * t + 1] + n[3 * t + 2] * n[3 * t + 2]), 1e-5);
        }
        TriangleMesh back = StlReader.read(f);
        assertEquals(m.vertexCount(), back.vertexCount());
        HalfEdgeMesh.of(back);
        assertNull(back.colors(), "STL carries no colours");
    }

    @Test
    void anObjCarriesColoursOnItsVertexLinesOnlyWhenAskedTo() throws Exception {
        TriangleMesh m = paintedFigure();
        Path plain = dir.resolve("plain.obj"), coloured = dir.resolve("coloured.obj");
        MeshExport.forFile(plain).write(m, null, Map.of(), plain);
        new MeshExport(MeshFormat.OBJ, true, Double.NaN, true).write(m, null, Map.of(), coloured);
        assertNull(SpecMeshReaders.obj(plain).rgb(), "off by default");
        Read r = SpecMeshReaders.obj(coloured);
        for (int v = 0; v < m.vertexCount(); v++) {
            int c = m.color(v);
            assertEquals(c >> 16, r.rgb()[3 * v]);
            assertEquals((c >> 8) & 0xff, r.rgb()[3 * v + 1]);
            assertEquals(c & 0xff, r.rgb()[3 * v + 2]);
        }
        assertTrue(SpecMeshReaders.signedVolume(r) > 0);
        assertEquals(0, SpecMeshReaders.unmatchedEdges(r));
        assertArrayEquals(m.colors(), ObjReader.read(coloured).mesh().colors(), "the product's reader keeps them too");
        assertEquals(m.vertexCount(), MeshFiles.read(coloured).mesh().vertexCount());
    }

    @Test
    void anUnpaintedFigureWritesAPlyWithoutColourProperties() throws Exception {
        TriangleMesh m = TestFigures.cubeSphere(3);
        Path f = dir.resolve("plain.ply");
        MeshExport.forFile(f).write(m, null, Map.of(), f);
        assertNull(SpecMeshReaders.ply(f).rgb());
        assertNull(PlyReader.read(f).colors());
    }
}
