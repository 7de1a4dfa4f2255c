package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.Route;
import org.teddyx.geometry.triangulation.TriangulationMethod;

class FigureParametersTest {
    @Test
    void theThesisDefaultsAreElevationOneWithItsOwnRuleAndBSplines() {
        FigureParameters d = FigureParameters.defaults();
        assertEquals(1.0, d.elevation());
        assertEquals(ElevationMode.THESIS, d.elevationMode());
        assertEquals(Smoothing.BSPLINE, d.smoothing());
    }

    @Test
    void valuesOutsideTheirRangeAreRefusedNamingTheParameter() {
        FigureParameters d = FigureParameters.defaults();
        for (Runnable bad : List.<Runnable>of(() -> d.withElevation(0), () -> d.withElevation(Double.NaN),
                () -> d.withElevation(99), () -> d.withRoundness(-1), () -> d.withIterations(FigureParameters.MAX_ITERATIONS + 1))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, bad::run);
            assertTrue(e.getMessage().matches("(elevation|roundness|iterations) .*"), e.getMessage());
        }
    }

    @Test
    void theObjHeaderRecordsEveryParameterInAFixedOrder() {
        FigureParameters p = new FigureParameters(1.5, ElevationMode.TEDDY, 3, Smoothing.NONE, 0, false);
        assertEquals(List.of("elevation", "elevation mode", "roundness", "smoothing", "iterations", "refinement", "route",
                "triangulation", "inflation", "stroke repair"), List.copyOf(p.asHeader().keySet()));
        assertEquals(List.of("1.5", "teddy", "3", "none", "0", "off", "beautified", "exact", "chordal", "on"), List.copyOf(p.asHeader().values()));
        assertEquals("faithful", p.withFaithful(true).asHeader().get("route"));
        assertEquals("thesis", p.withMethod(TriangulationMethod.THESIS).asHeader().get("triangulation"));
        assertEquals("poisson", p.withInflation(org.teddyx.geometry.pipeline.InflationKind.POISSON).asHeader().get("inflation"));
        assertEquals("off", p.withRepair(false).asHeader().get("stroke repair"));
    }

    @Test
    void theDefaultFigureIsBeautifiedAndTheThesisRouteIsTheFaithfulOneWithItsRefinement() {
        FigureParameters d = FigureParameters.defaults();
        assertFalse(d.faithful());
        assertFalse(d.refinement());
        assertEquals(Route.BEAUTIFIED, d.figureOptions().route());
        FigureParameters thesis = FigureParameters.thesis();
        assertTrue(thesis.faithful() && thesis.refinement());
        assertEquals(Route.FAITHFUL, thesis.figureOptions().route());
        assertTrue(thesis.figureOptions().refine());
        assertEquals(d.inflationOptions(), thesis.inflationOptions(), "the same inflation on both routes");
        // The window shows the thesis's 2D stages whichever the route.
        assertTrue(d.figureOptions().thesisStages() && thesis.figureOptions().thesisStages());
    }

    /** The triangulation and the stroke repair are the window's own choices, not the thesis route's. */
    @Test
    void strokesAreRepairedAndTriangulatedExactlyUnlessAskedAndTheRouteLeavesBothAlone() {
        FigureParameters d = FigureParameters.defaults();
        assertTrue(d.repair());
        assertEquals(TriangulationMethod.EXACT, d.method());
        assertEquals(TriangulationMethod.EXACT, d.figureOptions().method());
        assertEquals(FigureOptions.DEFAULT.withThesisStages(true), d.figureOptions(), "the window's default figure is the product's");
        FigureParameters thesis = FigureParameters.thesis();
        assertTrue(thesis.repair());
        assertEquals(TriangulationMethod.EXACT, thesis.method());
        FigureParameters chosen = thesis.withMethod(TriangulationMethod.THESIS).withRepair(false);
        assertEquals(TriangulationMethod.THESIS, chosen.figureOptions().method());
        assertFalse(chosen.repair());
        assertEquals(chosen, chosen.withElevation(2).withRoundness(3).withElevation(chosen.elevation()).withRoundness(chosen.roundness()),
                "every other change keeps both choices");
    }
}
