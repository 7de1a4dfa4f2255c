package org.teddyx.ui;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.chordal.AxisEdge;
import org.teddyx.geometry.chordal.ChordalAxis;
import org.teddyx.geometry.chordal.ChordalTriangulation;
import org.teddyx.geometry.pipeline.Figure;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.Triangle;
import org.teddyx.geometry.triangulation.Triangulation;
import org.teddyx.geometry.triangulation.Triangulator;
import org.teddyx.mesh.MeshQuality;

/**
 * The whole pipeline behind the sketchpad, {@link TeddyPipeline} with the thesis's 2D stages kept:
 * the stroke is filtered, repaired (unless the parameters say to refuse a self-crossing stroke, as
 * the thesis does) and validated, split into convex pieces and triangulated (thesis Section II;
 * the exact CDT, or the approximate one when asked), its chordal axis pruned and fanned, and the
 * result inflated, smoothed, beautified (unless faithful to the thesis) and refined when asked
 * (Section III), each stage once. Every 2D stage comes back as an overlay in the pad's coordinates.
 */
public final class StrokeToFigure implements FigurePipeline {
    private static final String INVALID = "invalid stroke: ";

    @Override
    public FigureResult build(SketchedStroke sketched, FigureParameters parameters) throws InvalidStrokeException {
        Figure figure;
        try {
            figure = TeddyPipeline.build(sketched.stroke(), -1, parameters.repair(), parameters.figureOptions());
        } catch (org.teddyx.geometry.stroke.InvalidStrokeException e) {
            double[] where = e.where().map(p -> new double[] {p.x(), p.y()}).orElse(null);
            // The window says "invalid stroke:" itself, as the thesis's message does.
            String reason = e.getMessage().startsWith(INVALID) ? e.getMessage().substring(INVALID.length()) : e.getMessage();
            throw new InvalidStrokeException(reason, where);
        }
        Stroke polygon = figure.polygon();
        Triangulation cdt = figure.cdt();
        ChordalTriangulation pruned = figure.pruned();
        List<int[]> diagonals = figure.thesisStages().map(Triangulator.Stages::diagonals).orElse(List.of());

        List<StageOverlay> overlays = new ArrayList<>();
        overlays.add(StageOverlay.ofSegments(StageOverlay.Stage.POLYGON, outline(polygon)));
        overlays.add(StageOverlay.ofSegments(StageOverlay.Stage.CONVEX_SPLITS, diagonals(polygon, diagonals)));
        overlays.add(StageOverlay.ofTriangles(StageOverlay.Stage.CDT, triangles(cdt.points(), cdt.triangles())));
        overlays.add(StageOverlay.ofSegments(StageOverlay.Stage.CHORDAL_AXIS, axis(figure.initialAxis().orElseGet(() -> ChordalAxis.of(cdt)))));
        overlays.add(StageOverlay.ofTriangles(StageOverlay.Stage.PRUNED_TRIANGULATION, triangles(pruned.points(), pruned.triangles())));
        return new FigureResult(overlays, figure.mesh(), MeshQuality.of(figure.mesh()).brief());
    }

    private static double[] outline(Stroke p) {
        double[] seg = new double[4 * p.size()];
        for (int i = 0; i < p.size(); i++) {
            int j = (i + 1) % p.size();
            seg[4 * i] = p.x(i);
            seg[4 * i + 1] = p.y(i);
            seg[4 * i + 2] = p.x(j);
            seg[4 * i + 3] = p.y(j);
        }
        return seg;
    }

    private static double[] diagonals(Stroke p, List<int[]> diagonals) {
        double[] seg = new double[4 * diagonals.size()];
        for (int k = 0; k < diagonals.size(); k++) {
            int[] d = diagonals.get(k);
            seg[4 * k] = p.x(d[0]);
            seg[4 * k + 1] = p.y(d[0]);
            seg[4 * k + 2] = p.x(d[1]);
            seg[4 * k + 3] = p.y(d[1]);
        }
        return seg;
    }

    private static double[] triangles(List<Point2> points, List<Triangle> triangles) {
        double[] out = new double[6 * triangles.size()];
        int k = 0;
        for (Triangle t : triangles) {
            for (int c = 0; c < 3; c++) {
                Point2 p = points.get(t.corner(c));
                out[k++] = p.x();
                out[k++] = p.y();
            }
        }
        return out;
    }

    private static double[] axis(ChordalAxis axis) {
        double[] seg = new double[4 * axis.edges().size()];
        int k = 0;
        for (AxisEdge e : axis.edges()) {
            Point2 a = axis.points().get(e.from()), b = axis.points().get(e.to());
            seg[k++] = a.x();
            seg[k++] = a.y();
            seg[k++] = b.x();
            seg[k++] = b.y();
        }
        return seg;
    }
}
