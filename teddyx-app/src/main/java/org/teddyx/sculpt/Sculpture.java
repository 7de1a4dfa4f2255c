package org.teddyx.sculpt;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.halfedge.EditJournal;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.refine.QuadricRefiner;
import org.teddyx.geometry.refine.SharpEdges;
import org.teddyx.mesh.TriangleMesh;

/**
 * A figure being sculpted (the thesis's abstract: the crude figure "refined by carving and
 * extruding details from it using a haptic device, much as a sculptor does with stone or clay").
 *
 * <p>A stroke is what happens between engaging the tool and letting go: a run of
 * {@link #stamp steps}, each of which moves the vertices under the {@link SphereTool} with a
 * smooth falloff ({@link SphereStamp}), remeshes the edges there ({@link DynamicTopology}: split
 * long, collapse short, flip towards Delaunay) and refines the region on its local quadrics
 * ({@link QuadricRefiner#refineLocal}, thesis Section III: refinement "after every edit"). The
 * surface stays a closed 2-manifold throughout. Each stroke is one step of the undo history.
 *
 * <p>Consumers that mirror the surface (the graphic buffers, the haptic model) each take a
 * {@link SurfaceChanges} from {@link #watch} and update only what it names.
 *
 * <p>Not thread-safe: one thread (the sculpting worker) does everything, so neither the servo
 * thread nor the user interface ever waits for it.
 */
public final class Sculpture {
    /** A step longer than this (the worker fell behind) is cut short, so the surface never jumps. */
    static final double MAX_STEP_SECONDS = 0.05;
    /** A step moves the surface by at most this fraction of the target edge length, so topology keeps up. */
    static final double MAX_STEP_EDGE_FRACTION = 0.5;

    private final HalfEdgeMesh mesh;
    private final SculptOptions options;
    private final SharpEdges sharp;
    private final QuadricRefiner refiner;
    private final SculptHistory history;
    private final List<SurfaceChanges> watchers = new ArrayList<>();
    private final ToolRegion region = new ToolRegion();
    private final SphereStamp sphereStamp = new SphereStamp();
    private final DynamicTopology topology = new DynamicTopology();
    private final SlotSet work = new SlotSet();
    private final SlotSet touched = new SlotSet();
    private final SlotSet removedFaces = new SlotSet();
    private boolean inStroke;
    private long steps;

    /**
     * @throws org.teddyx.geometry.halfedge.NonManifoldMeshException when the figure is not a
     *     closed, consistently oriented 2-manifold (only those can be sculpted as clay)
     */
    public Sculpture(TriangleMesh figure, SculptOptions options) {
        this.mesh = HalfEdgeMesh.of(figure);
        this.options = options;
        this.sharp = SharpEdges.detect(mesh, options.refine().sharpAngle());
        this.refiner = new QuadricRefiner(options.refine());
        this.history = new SculptHistory(options.historySteps());
    }

    public SculptOptions options() {
        return options;
    }

    /** A new consumer's view of the changes; its first look sees {@link SurfaceChanges#everything}. */
    public SurfaceChanges watch() {
        SurfaceChanges c = new SurfaceChanges();
        watchers.add(c);
        return c;
    }

    /** Stops reporting changes to {@code c}. */
    public void unwatch(SurfaceChanges c) {
        watchers.remove(c);
    }

    /** Engages the tool: the steps until {@link #endStroke} are one step of the undo history. */
    public void beginStroke() {
        if (!inStroke) {
            mesh.beginJournal();
            inStroke = true;
        }
    }

    public boolean inStroke() {
        return inStroke;
    }

    /** Lets go of the tool: the stroke goes onto the undo history (unless it changed nothing). */
    public void endStroke() {
        if (inStroke) {
            inStroke = false;
            EditJournal j = mesh.endJournal();
            if (!j.isEmpty()) {
                history.push(j);
            }
        }
    }

    /**
     * One step of a stroke with the tool's centre at (x, y, z), lasting {@code seconds} (the
     * surface under the centre moves by the tool's strength times that). Outside a stroke, the
     * step is a stroke of its own.
     *
     * @return whether the tool touched the surface (some vertex lay inside it)
     */
    public boolean stamp(SphereTool tool, double x, double y, double z, double seconds) {
        if (!(Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z))) {
            throw new IllegalArgumentException("tool centre (" + x + ", " + y + ", " + z + ") is not finite");
        }
        if (!inStroke) {
            beginStroke();
            try {
                return stamp(tool, x, y, z, seconds);
            } finally {
                endStroke();
            }
        }
        double target = options.detail() * tool.radius();
        double depth = Math.min(tool.depthFor(Math.min(Math.max(seconds, 0), MAX_STEP_SECONDS)),
                MAX_STEP_EDGE_FRACTION * target);
        region.gather(mesh, x, y, z, tool.radius());
        if (region.size() == 0) {
            return false;
        }
        sphereStamp.apply(mesh, region, tool, x, y, z, depth);
        work.clear();
        touched.clear();
        removedFaces.clear();
        for (int i = 0; i < region.size(); i++) {
            work.add(region.vertex(i));
            touched.add(region.vertex(i));
        }
        topology.remesh(mesh, sharp, work, target, touched, removedFaces);
        int[] changed = live(touched);
        sharp.redetectAround(mesh, changed);
        int[] refined = live(work);
        if (options.refine().iterations() > 0) {
            refiner.refineLocal(mesh, refined, sharp);
            sharp.redetectAround(mesh, refined);
        }
        for (SurfaceChanges c : watchers) {
            for (int v : changed) {
                c.vertex(v);
            }
            for (int v : refined) {
                c.vertex(v);
            }
            for (int i = 0; i < removedFaces.size(); i++) {
                c.face(removedFaces.get(i));
            }
        }
        steps++;
        return true;
    }

    /** Undoes the newest stroke (ending one in progress first); false when there is none. */
    public boolean undo() {
        endStroke();
        EditJournal j = history.takeUndo();
        if (j == null) {
            return false;
        }
        mesh.undo(j);
        afterHistoryMove(j);
        return true;
    }

    /** Redoes the newest undone stroke; false when there is none. */
    public boolean redo() {
        endStroke();
        EditJournal j = history.takeRedo();
        if (j == null) {
            return false;
        }
        mesh.redo(j);
        afterHistoryMove(j);
        return true;
    }

    private void afterHistoryMove(EditJournal j) {
        SlotSet vertices = new SlotSet();
        SlotSet faces = new SlotSet();
        j.touched(mesh, vertices::add, faces::add);
        int[] live = live(vertices);
        sharp.redetectAround(mesh, live);
        for (SurfaceChanges c : watchers) {
            for (int i = 0; i < vertices.size(); i++) {
                c.vertex(vertices.get(i));
            }
            for (int i = 0; i < faces.size(); i++) {
                c.face(faces.get(i));
            }
        }
    }

    public int undoSteps() {
        return history.undoSteps();
    }

    public int redoSteps() {
        return history.redoSteps();
    }

    /** Bytes the undo history holds. */
    public long historyBytes() {
        return history.footprintBytes();
    }

    /** Steps applied so far (all strokes). */
    public long steps() {
        return steps;
    }

    /**
     * The live surface, for reading on the sculpting thread (the graphic and haptic updates).
     * Changing it directly bypasses the history and the change reports.
     */
    public HalfEdgeMesh mesh() {
        return mesh;
    }

    /** The sharp edges kept while sculpting. */
    public SharpEdges sharpEdges() {
        return sharp;
    }

    /** The figure as it is now, as the immutable value saved to OBJ and handed to other packages. */
    public TriangleMesh toTriangleMesh() {
        return mesh.toTriangleMesh();
    }

    /** The figure as it is now with, for each triangle slot, its index in that figure. */
    public SurfaceSnapshot snapshot() {
        int[] index = new int[mesh.faceSlots()];
        int k = 0;
        for (int f = 0; f < index.length; f++) {
            index[f] = mesh.isFaceDeleted(f) ? -1 : k++;
        }
        return new SurfaceSnapshot(mesh.toTriangleMesh(), index);
    }

    /** The signed volume the surface encloses (divergence theorem over its triangles). */
    public double volume() {
        double sum = 0;
        for (int f = 0; f < mesh.faceSlots(); f++) {
            if (!mesh.isFaceDeleted(f)) {
                int h = mesh.faceHalfEdge(f);
                int a = mesh.origin(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
                sum += mesh.x(a) * (mesh.y(b) * mesh.z(c) - mesh.z(b) * mesh.y(c))
                        - mesh.y(a) * (mesh.x(b) * mesh.z(c) - mesh.z(b) * mesh.x(c))
                        + mesh.z(a) * (mesh.x(b) * mesh.y(c) - mesh.y(b) * mesh.x(c));
            }
        }
        return sum / 6;
    }

    private int[] live(SlotSet s) {
        int n = 0;
        int[] out = new int[s.size()];
        for (int i = 0; i < s.size(); i++) {
            int v = s.get(i);
            if (SurfaceChanges.isLive(mesh, v)) {
                out[n++] = v;
            }
        }
        return n == out.length ? out : java.util.Arrays.copyOf(out, n);
    }
}
