package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.Point2;

/** Validation names what is wrong and where; repair fixes pen artefacts and only those. */
class StrokeValidationTest {
    static Stroke fixture(String name) throws IOException {
        try (InputStream in = StrokeValidationTest.class.getResourceAsStream("/strokes/" + name + ".json")) {
            return StrokeFiles.parseJson(new String(in.readAllBytes(), StandardCharsets.UTF_8));
        }
    }

    private static Stroke stroke(double... xy) {
        double[] x = new double[xy.length / 2], y = new double[xy.length / 2];
        for (int i = 0; i < x.length; i++) {
            x[i] = xy[2 * i];
            y[i] = xy[2 * i + 1];
        }
        return Stroke.of(x, y, null);
    }

    @Test
    void aBowTieIsRejectedNamingBothCrossingSegments() {
        var e = assertThrows(InvalidStrokeException.class, () -> StrokeValidator.validate(stroke(0, 0, 10, 10, 10, 0, 0, 10)));
        assertTrue(e.getMessage().contains("segment 0-1 (0.0, 0.0)-(10.0, 10.0)"), e.getMessage());
        assertTrue(e.getMessage().contains("segment 2-3 (10.0, 0.0)-(0.0, 10.0)"), e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
    }

    @Test
    void tooFewPointsZeroAreaAndNonFiniteCoordinatesAreRejected() {
        assertTrue(assertThrows(InvalidStrokeException.class, () -> StrokeValidator.validate(stroke(1, 1, 2, 2, 1, 1)))
                .getMessage().contains("2 distinct points"));
        assertTrue(assertThrows(InvalidStrokeException.class, () -> StrokeValidator.validate(stroke(0, 0, 1, 1, 2, 2, 3, 3)))
                .getMessage().contains("zero area"));
        String nan = assertThrows(InvalidStrokeException.class,
                () -> StrokeValidator.validate(Stroke.of(new double[] {0, 1, Double.NaN}, new double[] {0, 0, 1}, new int[] {4, 5, 6})))
                .getMessage();
        assertTrue(nan.contains("point 2") && nan.contains("line 6") && nan.contains("not a finite"), nan);
    }

    @Test
    void aSpikeFoldingBackOverItselfIsNotSimple() {
        assertFalse(StrokeValidator.isValid(stroke(0, 0, 10, 0, 10, 10, 10, 5, 10, 12, 0, 10)));
    }

    @Test
    void repairTrimsTheSeamOvershootOfAPenCircle() throws IOException {
        Stroke raw = StrokeFilter.filter(fixture("overshoot"));
        assertFalse(StrokeValidator.isValid(raw), "the fixture must overshoot");
        Stroke repaired = StrokeRepair.repair(raw);
        assertTrue(StrokeValidator.isValid(repaired));
        // Almost all of the drawn area survives: only the sliver between the overlapping ends goes.
        double before = Math.abs(raw.doubleSignedArea()), after = Math.abs(repaired.doubleSignedArea());
        assertTrue(after > 0.9 * before && repaired.size() > 0.85 * raw.size(), before + " -> " + after);
    }

    @Test
    void repairCutsTinyCornerLoops() throws IOException {
        Stroke raw = StrokeFilter.filter(fixture("corner-loops"), 0);
        assertFalse(StrokeValidator.isValid(raw), "the fixture must have loops");
        Stroke repaired = StrokeRepair.repair(raw);
        assertTrue(StrokeValidator.isValid(repaired));
        assertEquals(Math.abs(raw.doubleSignedArea()), Math.abs(repaired.doubleSignedArea()), 0.02 * Math.abs(raw.doubleSignedArea()));
    }

    @Test
    void aFigureEightIsStillRejectedWithBothLobesNamed() throws IOException {
        var e = assertThrows(InvalidStrokeException.class, () -> StrokeRepair.repair(StrokeFilter.filter(fixture("figure-eight"))));
        assertTrue(e.getMessage().contains("crosses itself") && e.getMessage().contains("too large"), e.getMessage());
    }

    @Test
    void aValidStrokeComesBackFromRepairUnchanged() throws IOException {
        Stroke blob = StrokeFilter.filter(fixture("blob"), 0);
        assertEquals(blob, StrokeRepair.repair(blob));
    }

    @Test
    void filteredPointsAreAtLeastTheMinimumDistanceApartRoundTheLoop() throws IOException {
        Stroke raw = fixture("overshoot");
        assertEquals(StrokeFilter.filter(raw, StrokeFilter.DEFAULT_RELATIVE_DISTANCE * raw.diagonal()), StrokeFilter.filter(raw));
        double d = 0.04 * raw.diagonal();
        Stroke f = StrokeFilter.filter(raw, d);
        assertTrue(f.size() < raw.size() && f.size() > 10);
        for (int i = 0; i < f.size(); i++) {
            int j = (i + 1) % f.size();
            assertTrue(Math.hypot(f.x(i) - f.x(j), f.y(i) - f.y(j)) >= d, "points " + i + " and " + j);
        }
        assertEquals(raw.point(0), f.point(0));
    }
}
