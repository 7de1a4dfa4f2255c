package org.teddyx.geometry.triangulation;

import java.util.Arrays;

/**
 * Neighbours of the triangles of a flat triangle array: {@code neighbor[3t + i]} is the triangle
 * across edge i of triangle t, the edge from corner i to corner i + 1 (mod 3), or -1 when that
 * edge is on the boundary. Triangles must be consistently oriented, so a shared edge appears once
 * in each direction.
 */
public final class TriangleAdjacency {
    private TriangleAdjacency() {}

    /**
     * @throws IllegalArgumentException when an edge is used twice in the same direction (the
     *         triangles overlap or are inconsistently oriented), naming the edge
     */
    public static int[] neighbors(int[] triangles) {
        int corners = triangles.length;
        int[] neighbor = new int[corners];
        Arrays.fill(neighbor, -1);
        // Open addressing on the directed edge (a, b) -> corner index 3t + i.
        int capacity = Integer.highestOneBit(Math.max(4, corners * 2)) << 1;
        long[] keys = new long[capacity];
        int[] values = new int[capacity];
        Arrays.fill(keys, -1L);
        int mask = capacity - 1;
        for (int c = 0; c < corners; c++) {
            long key = key(triangles[c], triangles[next(c)]);
            int slot = slot(key, mask);
            while (keys[slot] != -1L) {
                if (keys[slot] == key) {
                    throw new IllegalArgumentException("edge " + triangles[c] + "-" + triangles[next(c)]
                            + " belongs to triangles " + values[slot] / 3 + " and " + c / 3 + " in the same direction");
                }
                slot = (slot + 1) & mask;
            }
            keys[slot] = key;
            values[slot] = c;
        }
        for (int c = 0; c < corners; c++) {
            long twin = key(triangles[next(c)], triangles[c]);
            int slot = slot(twin, mask);
            while (keys[slot] != -1L) {
                if (keys[slot] == twin) {
                    neighbor[c] = values[slot] / 3;
                    break;
                }
                slot = (slot + 1) & mask;
            }
        }
        return neighbor;
    }

    /** The corner after corner c in its triangle. */
    public static int next(int c) {
        return c % 3 == 2 ? c - 2 : c + 1;
    }

    private static long key(int a, int b) {
        return ((long) a << 32) | (b & 0xffffffffL);
    }

    private static int slot(long key, int mask) {
        long h = key * 0x9E3779B97F4A7C15L;
        return (int) (h >>> 33) & mask;
    }
}
