package org.teddyx.ui;

import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.teddyx.mesh.TriangleMesh;

/**
 * What the pipeline made of a stroke: the overlays of its 2D stages, the 3D figure, and its
 * quality figures (measured on the worker thread that built it; none from a pipeline that does
 * not measure them).
 */
public record FigureResult(List<StageOverlay> overlays, TriangleMesh mesh, String quality) {
    public FigureResult {
        overlays = List.copyOf(overlays);
        if (mesh == null) {
            throw new IllegalArgumentException("a figure result has a figure");
        }
    }

    /** A result whose figure's quality was not measured. */
    public FigureResult(List<StageOverlay> overlays, TriangleMesh mesh) {
        this(overlays, mesh, null);
    }

    /** The figure's quality in brief ({@code MeshQuality.brief}), when measured. */
    public Optional<String> qualityFigures() {
        return Optional.ofNullable(quality);
    }

    /** The overlays by stage; a stage given twice keeps the last. */
    public Map<StageOverlay.Stage, StageOverlay> byStage() {
        Map<StageOverlay.Stage, StageOverlay> m = new EnumMap<>(StageOverlay.Stage.class);
        for (StageOverlay o : overlays) {
            m.put(o.stage(), o);
        }
        return m;
    }
}
