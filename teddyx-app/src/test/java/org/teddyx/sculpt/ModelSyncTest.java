package org.teddyx.sculpt;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.haptics.CollisionModel;
import org.teddyx.haptics.Contacts;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

class ModelSyncTest {
    private static final SphereTool CARVE = new SphereTool(ToolMode.CARVE, 0.3, 1);

    @Test
    void theRefittedHapticModelFeelsWhatAFreshModelOfTheSculptedFigureFeels() {
        Sculpture s = new Sculpture(Icosphere.create(4, 1), SculptOptions.defaults());
        HapticModelSync haptic = new HapticModelSync(s);
        Random random = new Random(7);
        sameContacts(haptic.model(), s.toTriangleMesh(), random, "before sculpting");
        s.beginStroke();
        for (int step = 0; step < 12; step++) {
            s.stamp(step < 6 ? CARVE : CARVE.withMode(ToolMode.EXTRUDE), 0.05 * step, 0, 1, 0.02);
            CollisionModel refitted = haptic.update();

            assertTrue(refitted != null, "a step that moved the surface gives a new model");
            assertTrue(haptic.lastRebuiltChunks() * 4 < haptic.chunkCount(),
                    "step " + step + " rebuilt " + haptic.lastRebuiltChunks() + " of " + haptic.chunkCount() + " chunks");
            sameContacts(refitted, s.toTriangleMesh(), random, "step " + step);
        }
        s.endStroke();
        s.undo();
        sameContacts(haptic.update(), s.toTriangleMesh(), random, "after undo");
        s.redo();
        sameContacts(haptic.update(), s.toTriangleMesh(), random, "after redo");
        assertEquals(null, haptic.update(), "nothing changed: no new model");
    }

    /**
     * The oracle: a model built from scratch from the figure (the Collider's ordinary set-up).
     * Spheres around the edited pole, partly inside the figure, must find the same contacts: the
     * same depths along the same normals (ode4j works in floats, in frames scaled differently:
     * hence the tolerance). Where triangles meet at the contact point, GIMPACT merges their
     * contacts within one trimesh and names one of them, so which face is named, and whether two
     * near-equal contacts from neighbouring chunks come as one or two, depends on how the
     * triangles are chunked: faces and counts are not compared, contacts as depth and normal are.
     */
    private static void sameContacts(CollisionModel refitted, TriangleMesh figure, Random random, String when) {
        CollisionModel fresh = CollisionModel.prepare(figure);
        assertEquals(figure, refitted.mesh(), when + ": the model holds the sculpted figure");
        Contacts a = new Contacts(256), b = new Contacts(256);
        int compared = 0;
        for (int i = 0; i < 60; i++) {
            double theta = 0.4 * random.nextDouble(), phi = 2 * Math.PI * random.nextDouble();
            double r = 0.8 + 0.3 * random.nextDouble();
            double x = r * Math.sin(theta) * Math.cos(phi), y = r * Math.sin(theta) * Math.sin(phi), z = r * Math.cos(theta);
            refitted.collide(x, y, z, 0.1, a);
            fresh.collide(x, y, z, 0.1, b);
            compared += a.count();
            contained(a, b, when + " refitted at (" + x + ", " + y + ", " + z + ")");
            contained(b, a, when + " fresh at (" + x + ", " + y + ", " + z + ")");
        }
        assertTrue(compared > 100, when + ": only " + compared + " contacts compared");
    }

    private static void contained(Contacts from, Contacts in, String where) {
        for (int i = 0; i < from.count(); i++) {
            if (from.depth(i) < 1e-4) {
                continue; // a graze: float rounding may keep or drop it
            }
            boolean found = false;
            for (int j = 0; j < in.count() && !found; j++) {
                found = Math.abs(in.depth(j) - from.depth(i)) < 1e-4 && Math.abs(in.nx(j) - from.nx(i)) < 0.02
                        && Math.abs(in.ny(j) - from.ny(i)) < 0.02 && Math.abs(in.nz(j) - from.nz(i)) < 0.02;
            }
            assertTrue(found, where + ": triangle " + from.face(i) + " at depth " + from.depth(i) + " not matched " + dump(from) + " / " + dump(in));
        }
    }

    static String dump(Contacts c) {
        StringBuilder sb = new StringBuilder();
        for (int k = 0; k < c.count(); k++) {
            sb.append(String.format(" %d:%.5f(%.3f,%.3f,%.3f)", c.face(k), c.depth(k), c.nx(k), c.ny(k), c.nz(k)));
        }
        return sb.toString();
    }

    @Test
    void theGraphicBuffersHoldTheSculptedFigureAfterEveryStepUndoAndRedo() {
        Sculpture s = new Sculpture(Icosphere.create(3, 1), SculptOptions.defaults());
        GraphicModelSync graphic = new GraphicModelSync(s);
        sameBuffers(s, graphic, "at the start");
        s.beginStroke();
        for (int step = 0; step < 10; step++) {
            s.stamp(CARVE, 0, 0.03 * step, 1, 0.02);
            int written = graphic.update();
            assertTrue(written > 0 && written < s.mesh().faceSlots() / 3,
                    "step " + step + " rewrote " + written + " of " + s.mesh().faceSlots() + " slots");
            sameBuffers(s, graphic, "step " + step);
        }
        s.endStroke();
        s.undo();
        graphic.update();
        sameBuffers(s, graphic, "after undo");
        s.redo();
        graphic.update();
        sameBuffers(s, graphic, "after redo");
    }

    /** The oracle: the figure's own triangles and area-weighted vertex normals, slot by slot. */
    static void sameBuffers(Sculpture s, GraphicModelSync graphic, String when) {
        SurfaceSnapshot snap = s.snapshot();
        TriangleMesh m = snap.mesh();
        double[] vn = m.vertexNormals();
        float[] p = graphic.buffers().copyPositions(), n = graphic.buffers().copyNormals();
        assertEquals(s.mesh().faceSlots(), graphic.buffers().triangleSlots(), when);
        for (int f = 0; f < snap.triangleOfFace().length; f++) {
            int t = snap.triangleOfFace()[f];
            for (int c = 0; c < 3; c++) {
                for (int k = 0; k < 3; k++) {
                    int at = 9 * f + 3 * c + k;
                    if (t < 0) {
                        assertEquals(0f, p[at], when + ": empty slot " + f);
                        continue;
                    }
                    int v = m.corner(t, c);
                    double want = k == 0 ? m.x(v) : k == 1 ? m.y(v) : m.z(v);
                    assertEquals((float) want, p[at], when + ": slot " + f + " corner " + c);
                    assertEquals(vn[3 * v + k], n[at], 1e-5, when + ": normal of slot " + f + " corner " + c);
                }
            }
        }
    }
}
