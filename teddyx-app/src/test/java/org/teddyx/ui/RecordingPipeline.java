package org.teddyx.ui;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.teddyx.mesh.TriangleMesh;

/** The real pipeline, recording each call and the last figure it made, so a UI test can tell which figure is shown. */
final class RecordingPipeline implements FigurePipeline {
    private final FigurePipeline real;
    final List<FigureParameters> calls = new CopyOnWriteArrayList<>();
    volatile TriangleMesh lastFigure;

    RecordingPipeline(FigurePipeline real) {
        this.real = real;
    }

    @Override
    public FigureResult build(SketchedStroke stroke, FigureParameters parameters)
            throws InvalidStrokeException {
        calls.add(parameters);
        FigureResult r = real.build(stroke, parameters);
        lastFigure = r.mesh();
        return r;
    }
}
