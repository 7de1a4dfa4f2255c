package org.teddyx.geometry.remesh;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.StrokePreparation;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.testing.FigureStrokes;

/**
 * The curvature-adaptive sizing (with its surface fairing) against one length over the whole
 * figure projected onto the inflated surface (the default), on real pen blobs in
 * the thesis's elevation mode, whose flatter figures bend sharply along the rim: the sized figure
 * meets the dihedral bound (p99 at most 15 degrees, with half a degree of margin) and bends less
 * than the uniform one, within the same triangle budget and the edge-length spread bound. (The
 * uniform one missed the bound on most of these blobs while the thesis's mode raised chordal arcs;
 * raised from the lowered disc it meets it too, DiscInflationTest.)
 */
class CurvatureSizingTest {
    @Test
    void sizingFromCurvatureKeepsTheDihedralP99OfThesisModeBlobsUnderTheBound_andUnderOneLengths() {
        FigureOptions uniform = FigureOptions.DEFAULT.withInflation(InflationOptions.DEFAULT.withMode(ElevationMode.THESIS));
        FigureOptions sized = uniform.withRemesh(RemeshOptions.DEFAULT.withAdaptiveTriangles(RemeshOptions.ADAPTIVE_TRIANGLES));
        List<FigureStrokes.Named> blobs = FigureStrokes.blobs(1, 6);
        for (FigureStrokes.Named blob : blobs) {
            PlanarFigure figure = TeddyPipeline.flat(StrokePreparation.prepare(blob.stroke(), -1, true));
            MeshQuality a = MeshQuality.of(TeddyPipeline.shape(figure, sized).mesh());
            MeshQuality u = MeshQuality.of(TeddyPipeline.shape(figure, uniform).mesh());
            assertTrue(a.dihedralP99() <= 15.5, blob.name() + ": sized dihedral p99 " + a.dihedralP99());
            assertTrue(a.dihedralP99() < u.dihedralP99(), blob.name() + ": sized p99 " + a.dihedralP99() + ", uniform " + u.dihedralP99());
            assertTrue(a.dihedralMax() <= 60, blob.name() + ": sized dihedral max " + a.dihedralMax());
            assertTrue(a.edgeSpread() <= 0.35, blob.name() + ": edge-length spread " + a.edgeSpread());
            assertTrue(a.triangles() <= 15_000, blob.name() + ": " + a.triangles() + " triangles");
        }
    }
}
