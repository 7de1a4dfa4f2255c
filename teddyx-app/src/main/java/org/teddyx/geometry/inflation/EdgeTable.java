package org.teddyx.geometry.inflation;

import java.util.Arrays;

/**
 * Numbers the undirected edges of a triangulation (open addressing on the packed pair of point
 * indices) and counts the triangles on each; each edge remembers its first triangle's direction.
 */
final class EdgeTable {
    private final long[] keys;
    private final int[] ids;
    private final int mask;
    private int size;
    private int[] count;
    private int[] firstFrom;
    private int[] lo;
    private int[] hi;
    private boolean[] sameDirection;

    /** The edges of {@code triangles} (three point indices per triangle). */
    static EdgeTable of(int[] triangles) {
        EdgeTable table = new EdgeTable(triangles.length);
        for (int t = 0; t < triangles.length / 3; t++) {
            for (int c = 0; c < 3; c++) {
                table.add(triangles[3 * t + c], triangles[3 * t + (c + 1) % 3]);
            }
        }
        return table;
    }

    private EdgeTable(int expected) {
        int capacity = Integer.highestOneBit(Math.max(4, expected) * 2) * 2;
        keys = new long[capacity];
        Arrays.fill(keys, -1);
        ids = new int[capacity];
        mask = capacity - 1;
        count = new int[Math.max(4, expected)];
        firstFrom = new int[count.length];
        lo = new int[count.length];
        hi = new int[count.length];
        sameDirection = new boolean[count.length];
    }

    private void add(int from, int to) {
        int id = idOrAdd(from, to);
        if (count[id]++ == 0) {
            firstFrom[id] = from;
        } else if (firstFrom[id] == from) {
            sameDirection[id] = true;
        }
    }

    private int idOrAdd(int a, int b) {
        int min = Math.min(a, b), max = Math.max(a, b);
        long key = ((long) min << 32) | max;
        int slot = slot(key);
        while (keys[slot] != -1) {
            if (keys[slot] == key) {
                return ids[slot];
            }
            slot = (slot + 1) & mask;
        }
        keys[slot] = key;
        ids[slot] = size;
        lo[size] = min;
        hi[size] = max;
        return size++;
    }

    private int slot(long key) {
        long h = key * 0x9E3779B97F4A7C15L;
        return (int) (h >>> 40) & mask;
    }

    /** The id of edge {@code a}-{@code b}, or -1 when no triangle has it. */
    int id(int a, int b) {
        int min = Math.min(a, b), max = Math.max(a, b);
        long key = ((long) min << 32) | max;
        int slot = slot(key);
        while (keys[slot] != -1) {
            if (keys[slot] == key) {
                return ids[slot];
            }
            slot = (slot + 1) & mask;
        }
        return -1;
    }

    int size() {
        return size;
    }

    /** How many triangles have edge {@code id}. */
    int triangles(int id) {
        return count[id];
    }

    /** Whether two triangles run along edge {@code id} in the same direction (one is flipped). */
    boolean sameDirection(int id) {
        return sameDirection[id];
    }

    /** The point the first triangle with edge {@code id} leaves it from (its direction). */
    int firstFrom(int id) {
        return firstFrom[id];
    }

    /** The lower point index of edge {@code id}. */
    int low(int id) {
        return lo[id];
    }

    /** The higher point index of edge {@code id}. */
    int high(int id) {
        return hi[id];
    }
}
