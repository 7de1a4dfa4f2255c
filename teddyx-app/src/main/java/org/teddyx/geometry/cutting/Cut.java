package org.teddyx.geometry.cutting;

import org.teddyx.mesh.TriangleMesh;

/**
 * The figure after a cut: the part kept, closed by its cut faces.
 *
 * @param mesh the closed figure
 * @param faces how many cut faces close it (one per rim loop: a stroke across two arms gives two)
 * @param faceTriangles how many of its triangles make the cut faces
 * @param roundedFaces how many of the cut faces have their rim rounded: a rounding asked for is left
 *     out, that face's rim sharp, where its blend would cross the figure (a sliver of the part kept,
 *     or two pieces of it close together, the blends of their rims meeting) or fold it further than
 *     the sharp rim does (a sliver's wedge folded flat)
 */
public record Cut(TriangleMesh mesh, int faces, int faceTriangles, int roundedFaces) {
    /** Whether every cut face's rim is rounded. */
    public boolean rounded() {
        return roundedFaces == faces;
    }

    /**
     * What was left sharp of a rounding asked for, to follow "the rim" or "its rim" in a
     * message: empty when every rim is rounded.
     */
    public String sharpNote() {
        if (rounded()) {
            return "";
        }
        if (roundedFaces == 0) {
            return "left sharp: rounding would cross or fold the figure";
        }
        // Short: it ends up in the window's status line beside the rest of the cut's report.
        return String.format(java.util.Locale.ROOT, "left sharp on %d of %d faces (rounding would cross or fold the figure)", faces - roundedFaces,
                faces);
    }
}
