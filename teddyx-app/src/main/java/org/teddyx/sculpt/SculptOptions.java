package org.teddyx.sculpt;

import org.teddyx.geometry.refine.RefineOptions;

/**
 * How a {@link Sculpture} keeps its surface in shape while it is edited.
 *
 * @param detail the edge length dynamic topology aims for in the edited region, as a fraction of
 *        the tool's radius: edges longer than 4/3 of it are split, shorter than 4/5 of it
 *        collapsed, so a small tool leaves finer detail and a large one does not waste
 *        triangles; within a factor of 1.6 of the edges the stroke finds, and no coarser than the
 *        surface's curvature there allows ({@code StrokeDetail})
 * @param refine the local quadric refinement (the thesis's Section III, "after every edit") run
 *        on the edited region after every step, before the relaxation and smoothing; 0 iterations
 *        (the default) leaves it out
 * @param historySteps how many strokes can be undone (at least 50)
 */
public record SculptOptions(double detail, RefineOptions refine, int historySteps) {
    /** The fewest strokes the undo history keeps. */
    public static final int MIN_HISTORY = 50;

    public SculptOptions {
        if (!(detail >= 0.05 && detail <= 2)) {
            throw new IllegalArgumentException("detail must be in [0.05, 2] tool radii, got " + detail);
        }
        if (refine == null) {
            throw new IllegalArgumentException("refine options are required");
        }
        if (historySteps < MIN_HISTORY) {
            throw new IllegalArgumentException("the history must keep at least " + MIN_HISTORY + " strokes, got "
                    + historySteps);
        }
    }

    /**
     * Edges of 0.15 of the tool's radius (a 5 mm cursor on a figure filling the Falcon's
     * workspace leaves edges under a millimetre, about what a 100k-triangle figure has); no
     * quadric refinement (the step's tangential relaxation, projected back onto the sculpted
     * surface, evens the triangles out at a third of its cost, and its simultaneous moves could
     * turn triangles over: docs/sculpt.md); 100 strokes of undo.
     */
    public static SculptOptions defaults() {
        return new SculptOptions(0.15, RefineOptions.defaults().withIterations(0), 100);
    }

    public SculptOptions withDetail(double d) {
        return new SculptOptions(d, refine, historySteps);
    }

    public SculptOptions withRefine(RefineOptions r) {
        return new SculptOptions(detail, r, historySteps);
    }

    public SculptOptions withHistorySteps(int n) {
        return new SculptOptions(detail, refine, n);
    }
}
