package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.haptics.collision.AloneTriangle;
import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.haptics.collision.OdeChunk;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;

/**
 * On a bumpy figure GIMPACT's one call for a tick's many leaders often merges some of their
 * contacts (points that hash alike). The thesis model then keeps the call's contacts (each a copy
 * of one leader's own) and collides alone only the leaders the call did not report; its contacts
 * are still each leader's own, as ode4j gives it for the triangle alone. The oracles: each leader
 * collided on a fresh trimesh of its own, and the leaders collided together on a fresh trimesh.
 */
class LeaderMergeTest {
    @Test
    void aMergedCallCostsOnlyTheLeadersItTookOut_andTheContactsAreEachLeadersOwn() {
        TriangleMesh mesh = ForceShapingFacesTest.bumpy(Shapes.icosphere(6, 1), 0.01, 3);
        ViewTransform view = ViewTransform.fit(mesh.bounds(), DeviceCapabilities.NOVINT_FALCON,
                new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
        ChunkModel model = (ChunkModel) CollisionModel.prepare(mesh);
        Map<Integer, int[]> where = new HashMap<>(); // face: chunk, index there
        for (int c = 0; c < model.geomCount(); c++) {
            int[] t = model.chunk(c).triangles();
            for (int i = 0; i < t.length; i++) {
                where.put(t[i], new int[] {c, i});
            }
        }
        double radius = HapticSettings.DEFAULT_CURSOR_RADIUS / view.scale();
        double[] path = SlidePath.lap(mesh, view, HapticSettings.DEFAULT_CURSOR_RADIUS, 0.001, 2500);
        ForceShapingFaces shaping = new ForceShapingFaces(FaceNormalFilter.DEFAULT_PARALLEL_DEGREES);
        Contacts out = new Contacts(256), alone = new Contacts(4);
        double[] at = new double[3];
        int[] faces = new int[ForceShapingFaces.MAX_KEPT];
        int merged = 0;
        for (int s = 0; s < path.length / 3; s += 5) {
            view.toMesh(path[3 * s], path[3 * s + 1], path[3 * s + 2], at);
            long before = shaping.aloneCollides();
            int n = shaping.collide(model, at[0], at[1], at[2], radius, out);
            int k = shaping.leaderFaces(faces);
            int expectedAlone = k;
            if (k > 1 && k <= CollisionModel.CONTACTS_PER_COLLIDE) {
                int reported = reportedTogether(model, where, faces, k);
                expectedAlone = reported > 0 ? k - reported : k;
                if (reported > 0 && reported < k) {
                    merged++;
                }
            }
            assertEquals(expectedAlone, shaping.aloneCollides() - before, "leaders collided alone at sample " + s);
            // Each leader's own contact, and nothing else.
            int own = 0;
            for (int j = 0; j < k; j++) {
                int[] w = where.get(faces[j]);
                OdeChunk chunk = model.chunk(w[0]);
                alone.clear();
                model.placeSphere(at[0], at[1], at[2], radius);
                AloneTriangle.collide(model, chunk, w[1], faces[j], alone);
                for (int a = 0; a < alone.count(); a++, own++) {
                    int m = 0;
                    while (m < n && out.face(m) != faces[j]) {
                        m++;
                    }
                    assertTrue(m < n, "leader " + faces[j] + "'s contact at sample " + s);
                    assertEquals(alone.depth(a), out.depth(m), 0);
                    assertEquals(alone.nx(a), out.nx(m), 0);
                    assertEquals(alone.ny(a), out.ny(m), 0);
                    assertEquals(alone.nz(a), out.nz(m), 0);
                }
            }
            assertEquals(own, n, "contacts at sample " + s);
        }
        assertTrue(merged > 100, "samples whose one call merged some leaders: " + merged);
    }

    /** How many different leaders one ode4j call on a fresh trimesh of them all reports (0: not one per leader). */
    private static int reportedTogether(ChunkModel model, Map<Integer, int[]> where, int[] faces, int k) {
        float[] v = new float[9 * k];
        int[] corners = new int[3 * k];
        for (int j = 0; j < k; j++) {
            int[] w = where.get(faces[j]);
            OdeChunk chunk = model.chunk(w[0]);
            for (int c = 0; c < 3; c++) {
                System.arraycopy(chunk.vertices(), 3 * chunk.corners()[3 * w[1] + c], v, 9 * j + 3 * c, 3);
                corners[3 * j + c] = 3 * j + c;
            }
        }
        DTriMeshData data = OdeHelper.createTriMeshData();
        data.build(v, corners);
        DTriMesh geom = OdeHelper.createTriMesh(null, data, null, null, null);
        try {
            int n = model.odeCollideGeom(geom);
            long seen = 0;
            for (int i = 0; i < n; i++) {
                int t = model.buffer.get(i).side1;
                if ((seen & (1L << t)) != 0) {
                    return 0;
                }
                seen |= 1L << t;
            }
            return Long.bitCount(seen);
        } finally {
            geom.destroy();
            data.destroy();
        }
    }
}
