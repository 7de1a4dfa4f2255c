package org.teddyx.sculpt;

import java.util.Arrays;

/**
 * A set of mesh slots (vertex or triangle handles) in insertion order, with constant-time add and
 * a clear that costs what was added, so a step that touches 200 vertices of a million does not
 * pay for the million.
 */
final class SlotSet {
    private boolean[] member = new boolean[64];
    private int[] items = new int[64];
    private int size;

    /** Adds {@code slot}; returns whether it was new. */
    boolean add(int slot) {
        if (slot >= member.length) {
            member = Arrays.copyOf(member, Math.max(2 * member.length, slot + 1));
        }
        if (member[slot]) {
            return false;
        }
        member[slot] = true;
        if (size == items.length) {
            items = Arrays.copyOf(items, 2 * size);
        }
        items[size++] = slot;
        return true;
    }

    boolean contains(int slot) {
        return slot < member.length && member[slot];
    }

    int size() {
        return size;
    }

    int get(int i) {
        return items[i];
    }

    int[] toArray() {
        return Arrays.copyOf(items, size);
    }

    void clear() {
        for (int i = 0; i < size; i++) {
            member[items[i]] = false;
        }
        size = 0;
    }
}
