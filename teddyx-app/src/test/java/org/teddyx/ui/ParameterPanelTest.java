package org.teddyx.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Container;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.InflationKind;

/** The parameter panel greys out what does not shape the figure the parameters make. */
class ParameterPanelTest {
    private static Component named(Container root, String name) {
        for (Component c : root.getComponents()) {
            if (name.equals(c.getName())) {
                return c;
            }
            if (c instanceof Container k) {
                Component found = named(k, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    /** {smoothing enabled, iterations enabled, roundness enabled} with {@code p} shown. */
    private static boolean[] enabled(FigureParameters p) throws Exception {
        boolean[] out = new boolean[3];
        SwingUtilities.invokeAndWait(() -> {
            ParameterPanel panel = new ParameterPanel(p);
            out[0] = named(panel, "smoothing").isEnabled();
            out[1] = named(panel, "iterations").isEnabled();
            out[2] = named(panel, "roundness").isEnabled();
            String tip = ((JComponent) named(panel, "smoothing")).getToolTipText();
            String round = ((JComponent) named(panel, "roundness")).getToolTipText();
            if (!out[0] && p.inflation() == InflationKind.CHORDAL) {
                assertTrue(tip.contains("medial radius"), tip);
                assertTrue(round.contains("0: the crystalline chordal figure"), round);
            } else {
                assertTrue(round.startsWith("Subdivisions of each sleeve arc"), round);
            }
        });
        return out;
    }

    @Test
    void theSmoothingIsGreyedOutWhereTheFigureIsRaisedFromTheMedialRadius_andLiveOnTheThesissRoute() throws Exception {
        FigureParameters d = FigureParameters.defaults();
        for (ElevationMode mode : ElevationMode.values()) {
            boolean[] e = enabled(d.withElevationMode(mode));
            assertFalse(e[0] || e[1], mode + ": the default route's round figure takes no B-spline fitting");
            assertTrue(e[2], mode + ": roundness 0 still chooses the crystalline chordal figure");
        }
        boolean[] thesis = enabled(FigureParameters.thesis());
        assertTrue(thesis[0] && thesis[1] && thesis[2], "the thesis's route smooths the chordal axis");
        boolean[] crystalline = enabled(d.withRoundness(0));
        assertTrue(crystalline[0] && crystalline[1], "roundness 0 inflates the chordal arcs, smoothed");
        boolean[] none = enabled(FigureParameters.thesis().withSmoothing(Smoothing.NONE));
        assertTrue(none[0] && !none[1], "no smoothing, no iterations");
        boolean[] poisson = enabled(d.withInflation(InflationKind.POISSON));
        assertEquals(false, poisson[0] || poisson[1] || poisson[2], "the Poisson inflation has no chordal controls");
    }
}
