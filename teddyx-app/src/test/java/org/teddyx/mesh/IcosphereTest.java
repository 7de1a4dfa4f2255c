package org.teddyx.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class IcosphereTest {

    @Test
    void isAClosedOutwardSphereWithEulerCharacteristicTwo() {
        for (int level = 0; level <= 4; level++) {
            TriangleMesh m = Icosphere.create(level, 2.0);
            assertEquals(20 * (1 << (2 * level)), m.triangleCount());
            // V - E + F = 2 with E = 3F/2 for a closed triangle mesh.
            assertEquals(2, m.vertexCount() - 3 * m.triangleCount() / 2 + m.triangleCount());
            for (int v = 0; v < m.vertexCount(); v++) {
                assertEquals(2.0, Math.sqrt(m.x(v) * m.x(v) + m.y(v) * m.y(v) + m.z(v) * m.z(v)), 1e-12);
            }
            // Outward winding gives positive signed volume, approaching the sphere's 4/3 pi r^3.
            double volume = 0;
            for (int t = 0; t < m.triangleCount(); t++) {
                int a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
                volume += (m.x(a) * (m.y(b) * m.z(c) - m.z(b) * m.y(c))
                        - m.y(a) * (m.x(b) * m.z(c) - m.z(b) * m.x(c))
                        + m.z(a) * (m.x(b) * m.y(c) - m.y(b) * m.x(c))) / 6;
            }
            double sphere = 4.0 / 3 * Math.PI * 8;
            assertEquals(sphere, volume, sphere * (level >= 3 ? 0.02 : 0.5));
        }
    }
}
