package org.teddyx.haptics;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.haptics.collision.CollisionModel;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;

/**
 * A hash of every force and proxy position along the bench's lap, per force model, on a smooth
 * and a bumpy icosphere: run on two builds, equal hashes say a change to the servo tick's search
 * left its forces the same bit for bit.
 * {@code java -cp <test classpath> org.teddyx.haptics.LapFingerprint [LEVELS [MODELS]]}, e.g.
 * {@code 5,6,8 thesis,naive,proxy} (the default; no bumpy figure at level 8, whose build takes long).
 * The cursor comes in from outside as in the bench, then goes round the lap twice: as it is, and
 * with a little noise and a jump ahead and back every 97 ticks (the proxy's long moves).
 */
public final class LapFingerprint {
    private LapFingerprint() {}

    public static void main(String[] args) {
        int[] levels = Arrays.stream((args.length > 0 ? args[0] : "5,6,8").split(",")).mapToInt(Integer::parseInt).toArray();
        String models = args.length > 1 ? args[1] : "thesis,naive,proxy";
        for (int level : levels) {
            for (int bumpy = 0; bumpy < (level >= 8 ? 1 : 2); bumpy++) {
                TriangleMesh mesh = Shapes.icosphere(level, 1);
                if (bumpy == 1) {
                    mesh = ForceShapingFacesTest.bumpy(mesh, 0.01, 3);
                }
                ViewTransform view = ViewTransform.fit(mesh.bounds(), DeviceCapabilities.NOVINT_FALCON,
                        new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8);
                CollisionModel model = CollisionModel.prepare(mesh);
                double[] path = SlidePath.lap(mesh, view, HapticSettings.DEFAULT_CURSOR_RADIUS, 0.001, 2500);
                for (ForceModel fm : ForceModel.values()) {
                    if (models.contains(fm.word())) {
                        Collider collider = new Collider(HapticSettings.defaults(fm));
                        System.out.printf(Locale.ROOT, "L%d %-6s %-6s %016x  faults %d%n", level, bumpy == 1 ? "bumpy" : "smooth", fm.word(),
                                lap(collider, model, view, mesh, path, new Random(10L * level + bumpy)), collider.faultCount());
                    }
                }
            }
        }
    }

    private static long lap(Collider c, CollisionModel model, ViewTransform view, TriangleMesh mesh, double[] path, Random random) {
        c.setModel(model);
        c.setView(view);
        double[] pos = new double[3], force = new double[3], q = new double[3], centre = new double[3];
        double[] b = mesh.bounds();
        view.toDevice((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, centre);
        long t = 0, h = 17;
        for (int k = 0; k <= 100; k++) {
            double s = 1.5 - 0.5 * Math.min(1, k / 80.0);
            for (int j = 0; j < 3; j++) {
                pos[j] = centre[j] + s * (path[j] - centre[j]);
            }
            c.tick(pos, t += 1_000_000, force);
        }
        int n = path.length / 3;
        for (int lap = 0; lap < 2; lap++) {
            for (int i = 0; i < n; i++) {
                int k = lap == 1 && i % 97 == 0 ? (i + 20) % n : i;
                for (int j = 0; j < 3; j++) {
                    pos[j] = path[3 * k + j] + (lap == 1 ? 0.0003 * (random.nextDouble() - 0.5) : 0);
                }
                c.tick(pos, t += 1_000_000, force);
                c.computedForce(q);
                for (double v : q) {
                    h = 31 * h + Double.doubleToLongBits(v);
                }
                if (c.proxyPosition(q)) {
                    for (double v : q) {
                        h = 31 * h + Double.doubleToLongBits(v);
                    }
                }
                h = 31 * h + c.lastContactCount();
            }
        }
        return h;
    }
}
