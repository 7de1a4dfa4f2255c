package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;

/**
 * Along the bench's lap the thesis model builds an ode4j trimesh for its leaders only when the
 * leaders, as a set of triangles, change: a tick whose leaders are the last tick's ranked anew
 * collides the kept trimesh. The oracle counts the lap's ticks whose set of leader faces differs
 * from the last one collided together.
 */
class LeadersTrimeshKeptTest {
    @Test
    void aTrimeshIsBuiltOnlyWhenTheSetOfLeadersChanges() {
        TriangleMesh mesh = Shapes.icosphere(6, 1);
        ViewTransform view = ViewTransform.fit(mesh.bounds(), DeviceCapabilities.NOVINT_FALCON,
                new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
        ChunkModel model = (ChunkModel) CollisionModel.prepare(mesh);
        double radius = HapticSettings.DEFAULT_CURSOR_RADIUS / view.scale();
        double[] path = SlidePath.lap(mesh, view, HapticSettings.DEFAULT_CURSOR_RADIUS, 0.001, 2500);
        ForceShapingFaces shaping = new ForceShapingFaces(FaceNormalFilter.DEFAULT_PARALLEL_DEGREES);
        Contacts out = new Contacts(256);
        double[] at = new double[3];
        int[] faces = new int[ForceShapingFaces.MAX_KEPT], last = new int[0], lastInOrder = new int[0];
        long sets = 0, orders = 0;
        for (int i = 0; i < path.length / 3; i++) {
            view.toMesh(path[3 * i], path[3 * i + 1], path[3 * i + 2], at);
            shaping.collide(model, at[0], at[1], at[2], radius, out);
            int k = shaping.leaderFaces(faces);
            if (k < 2 || k > CollisionModel.CONTACTS_PER_COLLIDE) {
                continue; // collided alone, or each on its own: no trimesh of them together
            }
            int[] inOrder = Arrays.copyOf(faces, k), set = inOrder.clone();
            Arrays.sort(set);
            if (!Arrays.equals(set, last)) {
                sets++;
            }
            if (!Arrays.equals(inOrder, lastInOrder)) {
                orders++;
            }
            last = set;
            lastInOrder = inOrder;
        }
        // The lap meets leaders ranked anew, so a trimesh kept only for the same order would be
        // built more often than the sets change.
        assertTrue(orders > sets + 100, "leaders in another order on " + orders + " ticks, new sets on " + sets);
        assertEquals(sets, shaping.trimeshBuilds());
    }
}
