package org.teddyx.geometry.stroke;

import java.util.Comparator;
import java.util.Optional;
import java.util.TreeSet;
import org.teddyx.geometry.predicates.Predicates;
import org.teddyx.geometry.predicates.Segments;

/**
 * Finds whether a closed loop of points touches or crosses itself, in O(n log n): the
 * Shamos-Hoey sweep (M. I. Shamos and D. Hoey, "Geometric intersection problems", FOCS 1976).
 * A vertical line sweeps the points in (x, y) order; the segments it cuts are kept sorted from
 * bottom to top, and a segment is tested only against its neighbours in that order, when it
 * enters, and the two segments around it when it leaves. The leftmost contact is always between
 * two segments that were neighbours just before it, so the first contact found means the loop is
 * not simple, and finding none means it is.
 *
 * <p>Consecutive segments may share their common point and nothing else; any other common point
 * (a crossing, a touch, a repeated point, a segment folding back over the previous one) counts.
 * All decisions use the exact {@link Predicates}. The loop must have no two equal consecutive
 * points.
 */
final class SelfIntersections {
    /** Segments {@code first} and {@code second} (first &lt; second) share a point they must not. */
    record Contact(int first, int second) { }

    private final double[] x;
    private final double[] y;
    private final int n;
    private Contact found;

    private SelfIntersections(double[] x, double[] y) {
        this.x = x;
        this.y = y;
        this.n = x.length;
    }

    /** The first forbidden contact the sweep meets, or empty when the loop is simple. */
    static Optional<Contact> find(double[] x, double[] y) {
        return Optional.ofNullable(new SelfIntersections(x, y).sweep());
    }

    private Contact sweep() {
        if (n < 3) {
            return null;
        }
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        java.util.Arrays.sort(order, (a, b) -> compareXY(a, b));
        for (int k = 1; k < n; k++) {
            if (compareXY(order[k - 1], order[k]) == 0) {
                // A point repeated further on: the loop touches itself there.
                int a = order[k - 1], b = order[k];
                return contact(Math.min(a, b), Math.max(a, b));
            }
        }
        TreeSet<Integer> status = new TreeSet<>(Comparator.comparing((Integer s) -> s, this::compareSegments));
        for (int k = 0; k < n && found == null; k++) {
            int v = order[k];
            int before = (v + n - 1) % n;  // the segment ending at v
            int after = v;                  // the segment starting at v
            // Segments whose right end is v leave first, then those whose left end is v enter.
            for (int s : new int[] {before, after}) {
                if (found == null && rightEnd(s) == v) {
                    leave(status, s);
                }
            }
            for (int s : new int[] {before, after}) {
                if (found == null && leftEnd(s) == v) {
                    enter(status, s);
                }
            }
        }
        return found;
    }

    private void enter(TreeSet<Integer> status, int s) {
        status.add(s);
        if (found != null) {
            return;
        }
        Integer below = status.lower(s);
        Integer above = status.higher(s);
        if (below != null) {
            check(s, below);
        }
        if (above != null && found == null) {
            check(s, above);
        }
    }

    private void leave(TreeSet<Integer> status, int s) {
        Integer below = status.lower(s);
        Integer above = status.higher(s);
        status.remove(s);
        if (below != null && above != null && found == null) {
            check(below, above);
        }
    }

    private void check(int s, int t) {
        if (forbiddenContact(s, t)) {
            found = contact(Math.min(s, t), Math.max(s, t));
        }
    }

    private static Contact contact(int a, int b) {
        return new Contact(a, b);
    }

    /** True when segments s and t share a point other than the one consecutive segments share. */
    boolean forbiddenContact(int s, int t) {
        int s0 = s, s1 = (s + 1) % n, t0 = t, t1 = (t + 1) % n;
        if (!Segments.intersect(x[s0], y[s0], x[s1], y[s1], x[t0], y[t0], x[t1], y[t1])) {
            return false;
        }
        int shared = s1 == t0 ? s1 : t1 == s0 ? s0 : -1;
        if (shared < 0) {
            return true;
        }
        // Consecutive segments meet at their common point; any more means they overlap collinearly.
        int sOther = shared == s1 ? s0 : s1;
        int tOther = shared == t0 ? t1 : t0;
        if (Predicates.orient2d(x[sOther], y[sOther], x[shared], y[shared], x[tOther], y[tOther]) != 0) {
            return false;
        }
        return Segments.within(x[shared], y[shared], x[sOther], y[sOther], x[tOther], y[tOther])
                || Segments.within(x[shared], y[shared], x[tOther], y[tOther], x[sOther], y[sOther]);
    }

    private int compareXY(int a, int b) {
        int c = Double.compare(x[a], x[b]);
        return c != 0 ? c : Double.compare(y[a], y[b]);
    }

    private int leftEnd(int s) {
        int a = s, b = (s + 1) % n;
        return compareXY(a, b) < 0 ? a : b;
    }

    private int rightEnd(int s) {
        int a = s, b = (s + 1) % n;
        return compareXY(a, b) < 0 ? b : a;
    }

    /**
     * Bottom-to-top order of two segments the sweep line cuts at once: the one whose left end
     * came later is placed by the side of the other's line its left end lies on (its right end
     * decides when the left end is on that line). Consistent while no two segments have crossed,
     * which holds until the sweep finds its first contact. A contact seen here is recorded.
     */
    private int compareSegments(int s, int t) {
        if (s == t) {
            return 0;
        }
        int ls = leftEnd(s), lt = leftEnd(t);
        if (compareXY(ls, lt) < 0) {
            return -compareSegments(t, s);
        }
        int rt = rightEnd(t), rs = rightEnd(s);
        int side = Predicates.orient2d(x[lt], y[lt], x[rt], y[rt], x[ls], y[ls]);
        if (side == 0) {
            if (ls != lt && found == null) {
                // s starts on t's line, inside t's x-range: on t itself.
                check(s, t);
            }
            side = Predicates.orient2d(x[lt], y[lt], x[rt], y[rt], x[rs], y[rs]);
        }
        if (side == 0) {
            if (found == null) {
                check(s, t);
            }
            return Integer.compare(s, t);
        }
        return side;
    }
}
