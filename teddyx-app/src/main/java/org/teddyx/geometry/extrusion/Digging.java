package org.teddyx.geometry.extrusion;

import java.util.Locale;
import org.teddyx.mesh.TriangleMesh;

/**
 * Teddy's digging (Igarashi et al. 1999, Section 4.3): the two strokes of an extrusion with the
 * silhouette drawn into the figure make a cavity instead of a part. The surface inside the base
 * loop is taken away as for an extrusion, and the rim is swept along the silhouette's axis into
 * the figure, to a rounded floor; the joint is smoothed the same way, so the cavity's lip is round.
 * The figure stays closed and of its genus, and loses the cavity's volume. A cavity that would come
 * near the figure's far side (or any other part of its surface) is refused rather than let break
 * through.
 */
public final class Digging {
    private Digging() {}

    /**
     * Digs a cavity into a closed, manifold figure under the base loop (baseX, baseY) on its
     * front surface (its back one with {@code back}) along the silhouette (silhouetteX,
     * silhouetteY), both in the figure's x-y plane, read as for {@link Extrusion#extrude}: the
     * direction from the segment between the silhouette's ends towards its tip is into the figure.
     * The result's {@link Extruded#reach() reach} is the cavity's depth below the base's centre.
     *
     * @throws InvalidExtrusionException for the strokes {@link Extrusion#extrude} refuses, and
     * when the cavity would come within half an edge length of the figure's surface (break
     * through its far side)
     */
    public static Extruded dig(TriangleMesh figure, double[] baseX, double[] baseY, double[] silhouetteX, double[] silhouetteY,
            boolean back) {
        return Extrusion.build(figure, baseX, baseY, silhouetteX, silhouetteY, back, true);
    }

    /**
     * Whether a silhouette drawn in the base loop's own view goes into the figure: it does not
     * leave the loop. Its points, but for those within a tenth of its length of either end (which
     * only need to be near the loop), lie inside the loop. A window reading both strokes in one
     * view takes this as Teddy's digging stroke; a silhouette that leaves the loop pulls a part out.
     *
     * @throws InvalidExtrusionException when the base loop is not a simple closed loop
     */
    public static boolean goesInward(double[] baseX, double[] baseY, double[] silhouetteX, double[] silhouetteY) {
        BaseLoop loop = BaseLoop.of(baseX, baseY);
        int n = silhouetteX.length;
        double[] along = new double[n];
        for (int i = 1; i < n; i++) {
            along[i] = along[i - 1] + Math.hypot(silhouetteX[i] - silhouetteX[i - 1], silhouetteY[i] - silhouetteY[i - 1]);
        }
        double length = n == 0 ? 0 : along[n - 1];
        boolean tested = false;
        for (int i = 0; i < n; i++) {
            if (along[i] < 0.1 * length || along[i] > 0.9 * length) {
                continue;
            }
            if (loop.side(silhouetteX[i], silhouetteY[i]) < 0) {
                return false;
            }
            tested = true;
        }
        return tested;
    }

    /**
     * Refuses a cavity that would break through: each vertex of the swept surface past its first
     * {@code lifted} (the rings between the rim and the first sweep ring, which stand at the
     * surface by construction), and the six points {@code clearance} from it along the axes, lie
     * inside the figure as it was. A vertex nearer than that to any sheet of the surface has one
     * of them outside.
     */
    static void requireWithin(double[] part, int lifted, FigureShadow figure, double clearance) {
        for (int v = lifted; v < part.length / 3; v++) {
            double x = part[3 * v], y = part[3 * v + 1], z = part[3 * v + 2];
            for (int probe = 0; probe < 7; probe++) {
                double d = probe == 0 ? 0 : (probe % 2 == 1 ? clearance : -clearance);
                int axis = (probe - 1) / 2;
                double qx = x + (axis == 0 ? d : 0), qy = y + (axis == 1 ? d : 0), qz = z + (axis == 2 ? d : 0);
                if (!figure.inside(qx, qy, qz)) {
                    throw new InvalidExtrusionException(String.format(Locale.ROOT,
                            "the cavity would break through the figure's surface near (%.6g, %.6g, %.6g); draw a shallower silhouette",
                            x, y, z));
                }
            }
        }
    }
}
