package org.teddyx.geometry.extrusion;

import java.util.Arrays;
import java.util.Locale;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.remesh.SeamRemesher;
import org.teddyx.mesh.SelfIntersections;
import org.teddyx.mesh.TriangleMesh;

/**
 * Teddy's extrusion (Igarashi et al. 1999, Section 4.3, the algorithm in Section 5.3): a closed
 * base loop drawn on the figure, seen along its z axis, and a silhouette stroke pull a new part
 * out of it. The surface inside the base loop is taken away ({@link BaseHole}); the silhouette,
 * the base seen from the side, gives the axis and widths ({@link SilhouetteAxis}); the rim is
 * swept along that axis to a rounded cap ({@link SweptPart}) and stitched, in a fillet, to the
 * rim of a hole one edge length wider, and the joint is remeshed onto a rounded blend
 * ({@link SeamRemesher}). The result is closed and of the figure's genus; a painted figure keeps its colours, the new part taking the rim's mean colour.
 */
public final class Extrusion {
    private Extrusion() {}

    /**
     * How far, in edge lengths seen along z, the hole reaches past the base loop: the band the
     * part's first rings cross in a fillet, from the figure's surface up to the part's outline.
     */
    static final double FILLET = 1;

    /**
     * Extrudes a closed, manifold figure from the base loop (baseX, baseY) on its front surface
     * (its back one with {@code back}) along the silhouette (silhouetteX, silhouetteY), both in
     * the figure's x-y plane.
     *
     * @throws InvalidExtrusionException when the base loop misses the figure, crosses its
     * outline or itself, when the silhouette does not start and end at the base loop, crosses
     * itself or bends more sharply than its width, or when the figure is not a closed manifold
     */
    public static Extruded extrude(TriangleMesh figure, double[] baseX, double[] baseY, double[] silhouetteX, double[] silhouetteY,
            boolean back) {
        return build(figure, baseX, baseY, silhouetteX, silhouetteY, back, false);
    }

    /**
     * The extrusion, or with {@code dig} Teddy's digging ({@link Digging}): the same hole, axis,
     * sweep and joint, the sweep going into the figure instead of out of it, and its own test
     * of where the swept surface may lie.
     */
    static Extruded build(TriangleMesh figure, double[] baseX, double[] baseY, double[] silhouetteX, double[] silhouetteY,
            boolean back, boolean dig) {
        try {
            HalfEdgeMesh.of(figure);
        } catch (NonManifoldMeshException e) {
            throw new InvalidExtrusionException("the figure is not a closed manifold mesh: " + e.getMessage());
        }
        BaseLoop loop = BaseLoop.of(baseX, baseY);
        BaseHole hole = BaseHole.open(figure, loop, back);
        double[] outline = hole.outline;
        try {
            BaseHole wide = BaseHole.open(figure, loop.offset(FILLET * hole.spacing), back);
            wide.spacing = hole.spacing;
            hole = wide;
        } catch (InvalidExtrusionException e) {
            // the wider loop leaves the figure or crosses itself: the part stands on the loop's own rim
        }
        SilhouetteAxis axis = SilhouetteAxis.of(silhouetteX, silhouetteY, loop, hole.spacing);
        SweptPart part = SweptPart.sweep(hole.p, hole.rim, outline, hole.spacing, axis, dig);
        int old = hole.p.length / 3, added = part.positions.length / 3;
        if (dig) {
            Digging.requireWithin(part.positions, part.lifted, hole.shadow, 0.5 * hole.spacing);
        } else {
            requireOutside(part.positions, part.lifted, hole.shadow);
        }
        double[] positions = Arrays.copyOf(hole.p, hole.p.length + part.positions.length);
        System.arraycopy(part.positions, 0, positions, hole.p.length, part.positions.length);
        int[] triangles = Arrays.copyOf(hole.triangles, hole.triangles.length + part.triangles.length);
        System.arraycopy(part.triangles, 0, triangles, hole.triangles.length, part.triangles.length);
        // A painted figure's new part takes the rim's mean colour; -1 for a figure without colours.
        int partColor = hole.color == null ? -1 : meanColor(hole.color, hole.rim);
        TriangleMesh joined;
        if (hole.color == null) {
            joined = new TriangleMesh(positions, triangles);
        } else {
            int[] colors = Arrays.copyOf(hole.color, old + added);
            Arrays.fill(colors, old, old + added, partColor);
            joined = new TriangleMesh(positions, triangles, colors);
        }
        try {
            HalfEdgeMesh.of(joined);
        } catch (NonManifoldMeshException e) {
            throw new IllegalStateException("the extruded part does not close the figure: " + e.getMessage(), e);
        }
        requireClear(joined, hole.triangles.length / 3, dig);
        boolean[] seam = new boolean[old + added];
        for (int v : hole.rim) {
            seam[v] = true;
        }
        boolean[] swept = new boolean[old + added];
        Arrays.fill(swept, old, old + added, true);
        SeamRemesher.Remeshed blended = SeamRemesher.remesh(joined, seam, JOINT_RINGS, swept);
        return PartLast.of(blended, old, hole.rim.length, part.reach, partColor);
    }

    /**
     * How far, in the figure's edges, the rounded blend reaches on the figure's side of the joint
     * where the part rises at a right angle (further where the joint is sharper; the part is
     * remeshed whole): six reached a dihedral p99 over the edited region of 22.5 degrees at worst
     * on the random extrusions and cavities, eight 18.9.
     */
    static final int JOINT_RINGS = 8;

    /**
     * Refuses a part that runs into the figure: one of its vertices lies inside the figure as it
     * was. (The rings rise out of the hole along the base's facing direction, so only a
     * silhouette that bends back towards the figure brings them there.) The fillet's rings, the
     * first {@code lifted}, are left out: they leave the hole's rim along the surface taken away,
     * and over a convex surface lie a hair inside it, as its chords do.
     */
    private static void requireOutside(double[] part, int lifted, FigureShadow figure) {
        for (int v = lifted; v < part.length / 3; v++) {
            double x = part[3 * v], y = part[3 * v + 1], z = part[3 * v + 2];
            if (figure.inside(x, y, z)) {
                throw new InvalidExtrusionException(String.format(Locale.ROOT,
                        "the new part would run into the figure near (%.6g, %.6g, %.6g); draw the silhouette away from the figure", x, y, z));
            }
        }
    }

    /**
     * Refuses a part whose faces, the ones from {@code firstPart} on, cross the figure's or each
     * other: the vertex tests above miss a thin piece of the figure passing between two rings,
     * and a part bent round onto itself.
     */
    private static void requireClear(TriangleMesh joined, int firstPart, boolean dig) {
        SelfIntersections.meetingOfAdded(joined, firstPart).ifPresent(q -> {
            throw new InvalidExtrusionException(String.format(Locale.ROOT, dig
                    ? "the cavity would pass through the figure's surface near (%.6g, %.6g, %.6g); draw it shallower"
                    : "the new part would pass through the figure near (%.6g, %.6g, %.6g); draw the silhouette away from the figure",
                    q[0], q[1], q[2]));
        });
    }

    private static int meanColor(int[] color, int[] rim) {
        long r = 0, g = 0, b = 0;
        for (int v : rim) {
            r += color[v] >> 16 & 0xff;
            g += color[v] >> 8 & 0xff;
            b += color[v] & 0xff;
        }
        int m = rim.length;
        return (int) (r / m) << 16 | (int) (g / m) << 8 | (int) (b / m);
    }
}
