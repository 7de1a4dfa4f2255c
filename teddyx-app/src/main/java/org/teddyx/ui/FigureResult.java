package org.teddyx.ui;

import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.teddyx.mesh.TriangleMesh;

/**
 * What the pipeline made of a stroke: the overlays of its 2D stages and, once inflation has run,
 * the 3D figure and its quality figures (measured on the worker thread that built it). A pipeline
 * that has only its 2D half gives overlays and no figure.
 */
public record FigureResult(List<StageOverlay> overlays, TriangleMesh figure, String quality) {
    public FigureResult {
        overlays = List.copyOf(overlays);
    }

    /** A result whose figure's quality was not measured. */
    public FigureResult(List<StageOverlay> overlays, TriangleMesh figure) {
        this(overlays, figure, null);
    }

    /** The figure's quality in brief ({@code MeshQuality.brief}), when measured. */
    public Optional<String> qualityFigures() {
        return Optional.ofNullable(quality);
    }

    /** The figure, when the pipeline got as far as inflating it. */
    public Optional<TriangleMesh> mesh() {
        return Optional.ofNullable(figure);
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
