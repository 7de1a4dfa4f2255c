package org.teddyx.geometry.triangulation;

/**
 * A map from the directed edges (u, v) of one cavity of {@link ConstrainedDelaunay} to ints,
 * reused for every cavity: open addressing over flat arrays, emptied by moving to a new
 * generation instead of clearing, so that the recovery of an edge allocates nothing (a boxed
 * hash map per cavity was a tenth of the exact CDT's memory).
 */
final class CavityEdges {
    /** What {@link #get} returns for an edge not in the map. */
    static final int ABSENT = Integer.MIN_VALUE;

    private long[] keys = new long[64];
    private int[] values = new int[64];
    /** A slot holds an entry when its generation is the current one. */
    private int[] generation = new int[64];
    private int current = 1;

    /** Empties the map, with room for {@code entries} at most half the table. */
    void clear(int entries) {
        if (2 * entries > keys.length) {
            int capacity = Integer.highestOneBit(4 * entries - 1) << 1;
            keys = new long[capacity];
            values = new int[capacity];
            generation = new int[capacity];
            current = 0;
        }
        current++;
    }

    /** Maps u -> v to value, replacing what it mapped to. */
    void put(int u, int v, int value) {
        long key = key(u, v);
        int mask = keys.length - 1;
        int slot = slot(key, mask);
        while (generation[slot] == current && keys[slot] != key) {
            slot = (slot + 1) & mask;
        }
        generation[slot] = current;
        keys[slot] = key;
        values[slot] = value;
    }

    /** What u -> v maps to, or {@link #ABSENT}. */
    int get(int u, int v) {
        long key = key(u, v);
        int mask = keys.length - 1;
        for (int slot = slot(key, mask); generation[slot] == current; slot = (slot + 1) & mask) {
            if (keys[slot] == key) {
                return values[slot];
            }
        }
        return ABSENT;
    }

    private static long key(int u, int v) {
        return ((long) u << 32) | (v & 0xffffffffL);
    }

    private static int slot(long key, int mask) {
        return (int) ((key * 0x9E3779B97F4A7C15L) >>> 33) & mask;
    }
}
