package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.ode4j.ode.DContactGeom;
import org.ode4j.ode.DContactGeomBuffer;
import org.ode4j.ode.DSpace;
import org.ode4j.ode.DSphere;
import org.ode4j.ode.DTriMesh;
import org.ode4j.ode.DTriMeshData;
import org.ode4j.ode.OdeHelper;

/** The collision engine the haptic Collider is built on reports the face and depth we rely on. */
class OdeSphereTrimeshTest {

    @BeforeAll
    static void init() {
        OdeHelper.initODE2(0);
    }

    @AfterAll
    static void close() {
        OdeHelper.closeODE();
    }

    @Test
    void sphereResting_intoAFloorReportsTheTouchedTriangleAndItsDepth() {
        // A 2 x 2 floor at z = 0 made of a 4 x 4 grid of squares, each two triangles, normals +z.
        int n = 4;
        float[] v = new float[3 * (n + 1) * (n + 1)];
        for (int j = 0; j <= n; j++) {
            for (int i = 0; i <= n; i++) {
                int k = 3 * (j * (n + 1) + i);
                v[k] = -1 + 2f * i / n;
                v[k + 1] = -1 + 2f * j / n;
            }
        }
        int[] f = new int[6 * n * n];
        int q = 0;
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                f[q++] = a; f[q++] = b; f[q++] = d;   // lower-right triangle of the square
                f[q++] = a; f[q++] = d; f[q++] = c;   // upper-left triangle
            }
        }
        DSpace space = OdeHelper.createSimpleSpace();
        DTriMeshData data = OdeHelper.createTriMeshData();
        data.build(v, f);
        DTriMesh floor = OdeHelper.createTriMesh(space, data, null, null, null);
        double radius = 0.1;
        DSphere sphere = OdeHelper.createSphere(space, radius);

        // Centre well inside the lower-right triangle of square (i=2, j=1): x in (0, 0.5), y in (-0.5, 0), x-0 > y+0.5.
        double cx = 0.35, cy = -0.4, cz = 0.04;
        sphere.setPosition(cx, cy, cz);
        DContactGeomBuffer contacts = new DContactGeomBuffer(8);
        int count = OdeHelper.collide(floor, sphere, 8, contacts);
        assertTrue(count >= 1, "expected a contact, got " + count);
        int expectedFace = 2 * (1 * n + 2);
        boolean found = false;
        for (int i = 0; i < count; i++) {
            DContactGeom c = contacts.get(i);
            if (c.side1 == expectedFace) {
                found = true;
                assertEquals(radius - cz, c.depth, 1e-6, "penetration depth");
                assertEquals(1.0, Math.abs(c.normal.get2()), 1e-6, "normal along the floor's normal");
            }
        }
        assertTrue(found, "triangle " + expectedFace + " not among the " + count + " contacts");

        // Lifted clear of the floor: no contact at all.
        sphere.setPosition(cx, cy, radius + 0.01);
        assertEquals(0, OdeHelper.collide(floor, sphere, 8, contacts));
        space.destroy();
    }
}
