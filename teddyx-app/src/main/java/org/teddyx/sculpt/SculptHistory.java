package org.teddyx.sculpt;

import java.util.ArrayDeque;
import java.util.Deque;
import org.teddyx.geometry.halfedge.EditJournal;

/**
 * The strokes that can be undone and redone, newest last: each one the {@link EditJournal} of
 * what it changed, so a stroke costs memory in proportion to the region it touched and undoing
 * it restores the mesh exactly, handles and all. A new stroke forgets what could be redone; past
 * the step limit the oldest stroke is forgotten.
 */
final class SculptHistory {
    private final int limit;
    private final Deque<EditJournal> done = new ArrayDeque<>();
    private final Deque<EditJournal> undone = new ArrayDeque<>();

    SculptHistory(int limit) {
        this.limit = limit;
    }

    void push(EditJournal stroke) {
        undone.clear();
        done.addLast(stroke);
        while (done.size() > limit) {
            done.removeFirst();
        }
    }

    /** The stroke to undo (moved to the redo side), or null. */
    EditJournal takeUndo() {
        EditJournal j = done.pollLast();
        if (j != null) {
            undone.addLast(j);
        }
        return j;
    }

    /** The stroke to redo (moved back to the undo side), or null. */
    EditJournal takeRedo() {
        EditJournal j = undone.pollLast();
        if (j != null) {
            done.addLast(j);
        }
        return j;
    }

    int undoSteps() {
        return done.size();
    }

    int redoSteps() {
        return undone.size();
    }

    long footprintBytes() {
        long sum = 0;
        for (EditJournal j : done) {
            sum += j.footprintBytes();
        }
        for (EditJournal j : undone) {
            sum += j.footprintBytes();
        }
        return sum;
    }

    void clear() {
        done.clear();
        undone.clear();
    }
}
