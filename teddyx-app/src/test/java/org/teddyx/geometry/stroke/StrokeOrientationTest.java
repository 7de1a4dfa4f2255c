package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.TestPolygons;

/** The thesis's determinant vote, and where the exact rule has to take over. */
class StrokeOrientationTest {
    private static Stroke reversed(Stroke s) {
        double[] x = new double[s.size()], y = new double[s.size()];
        for (int i = 0; i < s.size(); i++) {
            x[i] = s.x(s.size() - 1 - i);
            y[i] = s.y(s.size() - 1 - i);
        }
        return Stroke.of(x, y, null);
    }

    @Test
    void aSquareTracedClockwiseOnTheYDownSketchpadHasPositiveDeterminants() {
        // On screen (y down): top-left, top-right, bottom-right, bottom-left is clockwise.
        Stroke s = Stroke.of(new double[] {0, 10, 10, 5, 0}, new double[] {0, 0, 10, 10, 10}, null);
        int[] signs = StrokeOrientation.determinantSigns(s);
        // Point 3 lies between collinear edges: it takes the sign of point 2 before it.
        assertEquals(1, signs[3]);
        assertEquals(ScreenOrientation.CLOCKWISE, StrokeOrientation.byMajorityVote(s));
        assertEquals(ScreenOrientation.CLOCKWISE, StrokeOrientation.of(s));
        assertEquals(ScreenOrientation.COUNTER_CLOCKWISE, StrokeOrientation.of(reversed(s)));
    }

    @Test
    void theVoteAgreesWithTheSignedAreaOnSmoothBlobs() {
        Random rnd = new Random(31);
        for (int k = 0; k < 200; k++) {
            Stroke s = TestPolygons.blob(rnd, 30 + rnd.nextInt(200), 0.05);
            ScreenOrientation byArea = s.doubleSignedArea() > 0 ? ScreenOrientation.CLOCKWISE : ScreenOrientation.COUNTER_CLOCKWISE;
            assertEquals(byArea, StrokeOrientation.byMajorityVote(s));
            assertEquals(byArea, StrokeOrientation.of(s));
        }
    }

    /** Pen jitter as large as the point spacing makes about half the points concave: the vote is a coin toss. */
    @Test
    void theVoteFailsOnSomeJitteryStrokesWhereTheExactRuleDoesNot() {
        Random rnd = new Random(32);
        int voteWrong = 0;
        for (int k = 0; k < 200; k++) {
            Stroke s = TestPolygons.blob(rnd, 200, 1.5);
            ScreenOrientation byArea = s.doubleSignedArea() > 0 ? ScreenOrientation.CLOCKWISE : ScreenOrientation.COUNTER_CLOCKWISE;
            assertEquals(byArea, StrokeOrientation.of(s));
            voteWrong += StrokeOrientation.byMajorityVote(s) == byArea ? 0 : 1;
        }
        org.junit.jupiter.api.Assertions.assertTrue(voteWrong > 0, "the vote never failed");
    }

    /** A comb has more concave points than convex ones: the vote is outnumbered, the exact rule is not. */
    @Test
    void aCombOutvotesTheThesisRuleButNotTheExactOne() {
        int teeth = 8;
        double[] x = new double[4 * teeth + 2], y = new double[4 * teeth + 2];
        int k = 0;
        // Back of the comb along y = 0, teeth hanging down to y = 10, each tooth a thin V.
        x[k] = 0;
        y[k++] = 0;
        x[k] = 4 * teeth;
        y[k++] = 0;
        for (int t = teeth - 1; t >= 0; t--) {
            x[k] = 4 * t + 3;
            y[k++] = 1;
            x[k] = 4 * t + 2.5;
            y[k++] = 10;
            x[k] = 4 * t + 2;
            y[k++] = 1.5;
            x[k] = 4 * t + 1;
            y[k++] = 1.2;
        }
        Stroke comb = Stroke.of(java.util.Arrays.copyOf(x, k), java.util.Arrays.copyOf(y, k), null);
        StrokeValidator.validate(comb);
        ScreenOrientation truth = comb.doubleSignedArea() > 0 ? ScreenOrientation.CLOCKWISE : ScreenOrientation.COUNTER_CLOCKWISE;
        assertEquals(truth, StrokeOrientation.of(comb));
        assertEquals(truth == ScreenOrientation.CLOCKWISE ? ScreenOrientation.COUNTER_CLOCKWISE : ScreenOrientation.CLOCKWISE,
                StrokeOrientation.byMajorityVote(comb));
    }
}
