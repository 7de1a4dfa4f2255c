package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;

import org.junit.jupiter.api.Test;
import org.ode4j.ode.DTriMesh;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

/** A leader's trimesh is built once while it stays a leader, gives the chunk's contact, and the least recently used gives way. */
class LeaderTrimeshesTest {
    @Test
    void keptTrimeshIsReusedAndGivesTheChunksContact() {
        TriangleMesh mesh = Icosphere.create(3, 1);
        ChunkModel model = (ChunkModel) CollisionModel.prepare(mesh);
        model.chunksNear(0, 0, 1, 0.2);
        OdeChunk chunk = model.hitChunk(0);
        LeaderTrimeshes trimeshes = new LeaderTrimeshes();
        DTriMesh first = trimeshes.of(chunk, 0);
        assertSame(first, trimeshes.of(chunk, 0));
        assertEquals(1, trimeshes.builds());
        // The same contact as the triangle collided on a trimesh built for it alone.
        int face = chunk.triangles()[0];
        double[] c = new double[3];
        for (int k = 0; k < 3; k++) {
            int v = mesh.corner(face, k);
            c[0] += mesh.x(v) / 3;
            c[1] += mesh.y(v) / 3;
            c[2] += mesh.z(v) / 3;
        }
        Contacts kept = new Contacts(4), alone = new Contacts(4);
        model.placeSphere(1.02 * c[0], 1.02 * c[1], 1.02 * c[2], 0.05);
        model.collideGeom(first, new int[] {face}, kept);
        AloneTriangle.collide(model, chunk, 0, face, alone);
        assertEquals(1, kept.count());
        assertEquals(alone.depth(0), kept.depth(0), 0);
        assertEquals(alone.nx(0), kept.nx(0), 0);
    }

    @Test
    void leastRecentlyUsedGivesWay() {
        ChunkModel model = (ChunkModel) CollisionModel.prepare(Icosphere.create(4, 1));
        model.chunksNear(0, 0, 1, 0.3);
        OdeChunk chunk = model.hitChunk(0);
        LeaderTrimeshes trimeshes = new LeaderTrimeshes();
        DTriMesh kept = trimeshes.of(chunk, 0);
        for (int i = 1; i <= LeaderTrimeshes.CAPACITY; i++) {
            trimeshes.of(chunk, 0); // used every time: never the least recent
            trimeshes.of(chunk, i % chunk.triangles().length == 0 ? 1 : i % chunk.triangles().length);
        }
        assertSame(kept, trimeshes.of(chunk, 0));
        long built = trimeshes.builds();
        assertEquals(LeaderTrimeshes.CAPACITY + 1, built);
        trimeshes.of(chunk, LeaderTrimeshes.CAPACITY); // used lately: still kept
        assertEquals(built, trimeshes.builds());
        assertNotSame(kept, trimeshes.of(chunk, 1)); // the least recently used: given way, built again
        assertEquals(built + 1, trimeshes.builds());
    }
}
