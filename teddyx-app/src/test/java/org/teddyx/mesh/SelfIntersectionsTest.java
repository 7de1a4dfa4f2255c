package org.teddyx.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Pairs of triangles, each case of how two faces may meet, against what the geometry says. */
class SelfIntersectionsTest {
    private static int count(double[] p, int[] f) {
        List<String> found = new ArrayList<>();
        SelfIntersections.find(p, f, found::add);
        return found.size();
    }

    @Test
    void separateTrianglesDoNotMeet() {
        double[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
        assertEquals(0, count(p, new int[] {0, 1, 2, 3, 4, 5}));
    }

    @Test
    void aTrianglePiercingAnotherMeetsIt() {
        double[] p = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, -1, 0.5, 0.5, 1, 3, 3, 0};
        assertEquals(1, count(p, new int[] {0, 1, 2, 3, 4, 5}));
    }

    @Test
    void aCornerTouchingAFaceCountsAsMeeting() {
        double[] p = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 0.5, 0.5, 1, 1, 3, 2};
        assertEquals(1, count(p, new int[] {0, 1, 2, 3, 4, 5}));
    }

    @Test
    void overlappingCoplanarTrianglesMeet() {
        double[] p = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 3, 0.5, 0, 0.5, 3, 0};
        assertEquals(1, count(p, new int[] {0, 1, 2, 3, 4, 5}));
    }

    @Test
    void neighboursAcrossAnEdgeMeetOnlyWhenFoldedFlatOntoEachOther() {
        double[] p = {0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0.5, 0};
        assertEquals(0, count(p, new int[] {0, 1, 2, 1, 0, 3}), "a flat hinge, opened");
        assertEquals(1, count(p, new int[] {0, 1, 2, 1, 0, 4}), "folded shut");
        double[] bent = {0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, 0.9, 0.1};
        assertEquals(0, count(bent, new int[] {0, 1, 2, 1, 0, 3}), "a sharp but open hinge");
    }

    @Test
    void neighboursAtACornerMeetWhenOneCutsThroughTheOther() {
        double[] p = {0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 1, -1, 0.2, 0.2, 1, 3, 3, 3};
        assertEquals(1, count(p, new int[] {0, 1, 2, 0, 3, 4}), "the second face's far edge passes through the first");
        assertEquals(0, count(p, new int[] {0, 1, 2, 0, 4, 5}), "both on one side");
    }

    @Test
    void coplanarNeighboursAtACornerMeetWhenTheirWedgesOverlap() {
        double[] p = {0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 0.2, 0, 0.2, 1, 0, -1, -0.2, 0, -0.2, -1, 0};
        assertEquals(1, count(p, new int[] {0, 1, 2, 0, 3, 4}), "one inside the other's corner");
        assertEquals(0, count(p, new int[] {0, 1, 2, 0, 5, 6}), "opposite corners");
    }
}
