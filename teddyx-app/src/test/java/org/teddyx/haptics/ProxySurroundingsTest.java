package org.teddyx.haptics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.haptics.collision.ChunkModel;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.haptics.collision.Contacts;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;

/** The proxy's bounded search of the mesh around it loses nothing: brute force and ode4j's contacts agree with it. */
class ProxySurroundingsTest {
    @Test
    void theBoundedSearch_movesTheProxyAsBruteForceDoes_onRandomPaths() {
        TriangleMesh[] meshes = {Icosphere.create(4, 1), ForceShapingFacesTest.bumpy(Icosphere.create(4, 1), 0.03, 7)};
        for (int m = 0; m < meshes.length; m++) {
            ChunkModel model = (ChunkModel) CollisionModel.prepare(meshes[m]);
            Random random = new Random(11 + m);
            double radius = 0.08;
            VirtualProxy fast = new VirtualProxy(new Contacts(256));
            VirtualProxy brute = new VirtualProxy(new Contacts(256), new ProxySurroundings(false));
            int held = 0;
            for (int path = 0; path < 6; path++) {
                fast.reset();
                brute.reset();
                double[] g = startOutside(random, 1.3);
                double[] v = {-g[0] * 0.004, -g[1] * 0.004, -g[2] * 0.004};
                for (int tick = 0; tick < 400; tick++) {
                    for (int k = 0; k < 3; k++) {
                        v[k] += 0.002 * random.nextGaussian() - 0.0004 * g[k];
                        g[k] += tick % 97 == 96 ? 20 * v[k] : v[k]; // now and then a jump ahead, as after a stall
                    }
                    boolean a = fast.update(model, g[0], g[1], g[2], radius), b = brute.update(model, g[0], g[1], g[2], radius);
                    assertEquals(b, a, "placed, mesh " + m + " path " + path + " tick " + tick);
                    if (!a) {
                        continue;
                    }
                    // Within rounding: on the bumpy figure two planes are now and then taken in another order.
                    String where = "mesh " + m + " path " + path + " tick " + tick;
                    assertEquals(brute.x(), fast.x(), 1e-9, where);
                    assertEquals(brute.y(), fast.y(), 1e-9, where);
                    assertEquals(brute.z(), fast.z(), 1e-9, where);
                    double lag = Math.hypot(Math.hypot(fast.x() - g[0], fast.y() - g[1]), fast.z() - g[2]);
                    held += lag > 0.01 * radius ? 1 : 0;
                }
            }
            assertTrue(held > 500, "ticks with the proxy held back by the surface, mesh " + m + ": " + held);
        }
    }

    @Test
    void thePlanesAreThoseOfOde4jsContacts_wheneverFewerThanTheMostTouch() {
        TriangleMesh mesh = ForceShapingFacesTest.bumpy(Icosphere.create(3, 1), 0.03, 3);
        ChunkModel model = (ChunkModel) CollisionModel.prepare(mesh);
        ProxySurroundings ours = new ProxySurroundings(true), theirs = new ProxySurroundings(true);
        Contacts contacts = new Contacts(256);
        Random random = new Random(4);
        int compared = 0;
        for (int i = 0; i < 3000; i++) {
            double[] p = startOutside(random, 0.95 + 0.15 * random.nextDouble());
            double radius = 0.05 + 0.1 * random.nextDouble(), reach = radius * (1 + VirtualProxy.SKIN);
            int n = ours.gather(model, p[0], p[1], p[2], reach, radius);
            int m = theirs.gather(contacts, model.collide(p[0], p[1], p[2], reach, contacts), reach, radius);
            if (m >= ProxySurroundings.MAX_PLANES) {
                continue; // then which of the equally near are kept may differ by GIMPACT's float rounding
            }
            assertEquals(m, n, "planes at " + p[0] + ", " + p[1] + ", " + p[2] + " r " + radius);
            for (int k = 0; k < n; k++) {
                double dot = ours.ux(k) * theirs.ux(k) + ours.uy(k) * theirs.uy(k) + ours.uz(k) * theirs.uz(k);
                assertTrue(dot > 1 - 1e-6, "plane " + k + " direction");
                assertEquals(theirs.gap(k), ours.gap(k), 1e-5 * radius, "plane " + k + " gap");
            }
            boolean penetrates = false;
            int touching = model.collide(p[0], p[1], p[2], radius, contacts);
            for (int c = 0; c < touching; c++) {
                penetrates |= contacts.overlap(c, radius) > VirtualProxy.TOUCH * radius + 1e-5 * radius;
            }
            if (penetrates) {
                assertTrue(ours.penetrates(model, p[0], p[1], p[2], radius, VirtualProxy.TOUCH * radius));
            }
            compared += n > 0 ? 1 : 0;
        }
        assertTrue(compared > 1000, "points with planes compared: " + compared);
    }

    @Test
    void readingTheNearestRunsFirst_movesTheProxyAsReadingTheNearestFourDid_within1e9Newton() {
        // The peer is the search as it was: the nearest four runs read first. The app reads eight
        // first, which measures a third of the triangles at 1.3M, and may offer two equally near
        // planes in another order; along the bench's lap, with noise and jumps (LapFingerprint's
        // laps), the spring force k (proxy - device) must agree within 1e-9 N.
        HapticSettings settings = HapticSettings.defaults(ForceModel.PROXY);
        double worst = 0;
        int held = 0;
        for (int level = 5; level <= 6; level++) {
            for (int bumpy = 0; bumpy < 2; bumpy++) {
                TriangleMesh mesh = Shapes.icosphere(level, 1);
                if (bumpy == 1) {
                    mesh = ForceShapingFacesTest.bumpy(mesh, 0.01, 3);
                }
                ViewTransform view = ViewTransform.fit(mesh.bounds(), DeviceCapabilities.NOVINT_FALCON,
                        new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
                ChunkModel model = (ChunkModel) CollisionModel.prepare(mesh);
                double[] path = SlidePath.lap(mesh, view, settings.cursorRadius(), 0.001, 2500);
                double radius = settings.cursorRadius() / view.scale();
                VirtualProxy app = new VirtualProxy(new Contacts(256), new ProxySurroundings(true, true, ProxySurroundings.FIRST_RUNS), true);
                VirtualProxy peer = new VirtualProxy(new Contacts(256), new ProxySurroundings(true, true, 4), true);
                Random random = new Random(10L * level + bumpy);
                double[] g = new double[3], centre = mesh.bounds();
                int n = path.length / 3;
                for (int tick = -100; tick < 2 * n; tick++) {
                    int lap = tick / n, i = tick % n, k = lap == 1 && i % 97 == 0 ? (i + 20) % n : i;
                    if (tick < 0) {
                        // In from outside, as a hand comes (the proxy is placed only clear of the figure).
                        view.toMesh(path[0], path[1], path[2], g);
                        double out = 1.5 - 0.5 * Math.min(1, (tick + 100) / 80.0);
                        for (int j = 0; j < 3; j++) {
                            double c = (centre[j] + centre[j + 3]) / 2;
                            g[j] = c + out * (g[j] - c);
                        }
                    } else {
                        double[] noisy = new double[3];
                        for (int j = 0; j < 3; j++) {
                            noisy[j] = path[3 * k + j] + (lap == 1 ? 0.0003 * (random.nextDouble() - 0.5) : 0);
                        }
                        view.toMesh(noisy[0], noisy[1], noisy[2], g);
                    }
                    boolean a = app.update(model, g[0], g[1], g[2], radius), b = peer.update(model, g[0], g[1], g[2], radius);
                    assertEquals(b, a, "placed, L" + level + " bumpy " + bumpy + " tick " + tick);
                    if (a) {
                        double apart = Math.hypot(Math.hypot(app.x() - peer.x(), app.y() - peer.y()), app.z() - peer.z());
                        worst = Math.max(worst, settings.stiffness() * apart * view.scale());
                        held += Math.hypot(Math.hypot(app.x() - g[0], app.y() - g[1]), app.z() - g[2]) > 0.01 * radius ? 1 : 0;
                    }
                }
            }
        }
        assertTrue(worst <= 1e-9, "spring forces apart by " + worst + " N");
        assertTrue(held > 10_000, "ticks with the proxy held back by the surface: " + held);
    }

    /** A random point at {@code distance} times the unit sphere's radius from its centre. */
    private static double[] startOutside(Random random, double distance) {
        double x = random.nextGaussian(), y = random.nextGaussian(), z = random.nextGaussian(), l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {distance * x / l, distance * y / l, distance * z / l};
    }
}
