package org.teddyx.haptics.collision;

/**
 * The query both bounding volume hierarchies here share ({@link ChunkTree}, {@link BoxTree}): flat
 * arrays of node boxes (min xyz, max xyz) and children, node 0 the root, a leaf's {@code left}
 * holding {@code -1 - item}. Walked with a caller's stack; allocates nothing.
 */
final class BoxHierarchy {
    private BoxHierarchy() {
    }

    /**
     * Writes into {@code out} the items whose boxes meet the sphere of radius {@code r} at
     * (x, y, z) and returns their number; {@code stack} must hold the tree's depth (64 is ample).
     * A sphere, not its box: on a curved surface the box's corners reach a third more of it.
     */
    static int sphere(double[] box, int[] left, int[] right, int nodes, double x, double y, double z, double r, int[] stack,
            int[] out) {
        double r2 = r * r;
        if (nodes == 0 || !meets(box, 0, x, y, z, r2)) {
            return 0;
        }
        // Each child is tested before it is pushed, so a box the sphere misses costs no trip
        // through the stack; the children go on in the same order as before (the right one is
        // taken first), so the items come out in the same order.
        int found = 0, top = 0;
        stack[top++] = 0;
        while (top > 0) {
            int node = stack[--top];
            int l = left[node];
            if (l < 0) {
                out[found++] = -1 - l;
                continue;
            }
            int rt = right[node];
            if (meets(box, l, x, y, z, r2)) {
                stack[top++] = l;
            }
            if (meets(box, rt, x, y, z, r2)) {
                stack[top++] = rt;
            }
        }
        return found;
    }

    /** Whether node {@code node}'s box meets the sphere of squared radius {@code r2} at (x, y, z). */
    private static boolean meets(double[] box, int node, double x, double y, double z, double r2) {
        int b = 6 * node;
        double dx = Math.max(0, Math.max(box[b] - x, x - box[b + 3]));
        double dy = Math.max(0, Math.max(box[b + 1] - y, y - box[b + 4]));
        double dz = Math.max(0, Math.max(box[b + 2] - z, z - box[b + 5]));
        return !(dx * dx + dy * dy + dz * dz > r2);
    }
}
