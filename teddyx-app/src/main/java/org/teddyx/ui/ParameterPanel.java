package org.teddyx.ui;

import java.awt.FlowLayout;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.triangulation.TriangulationMethod;

/**
 * The figure's parameters as controls: elevation, elevation mode, roundness, smoothing with its
 * iterations, refinement and the thesis's route on one row; on the next, the 2D step's choices
 * (the triangulation, exact or the thesis's approximate CDT, and whether strokes are repaired).
 * Every change is reported at once; the window previews it.
 */
public final class ParameterPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final JSpinner elevation;
    private final JComboBox<ElevationMode> mode = new JComboBox<>(ElevationMode.values());
    private final JSpinner roundness;
    private final JComboBox<Smoothing> smoothing = new JComboBox<>(Smoothing.values());
    private final JSpinner iterations;
    private final JCheckBox refinement = new JCheckBox("Refinement");
    private final JCheckBox faithful = new JCheckBox("Thesis route");
    private final JComboBox<TriangulationMethod> method = new JComboBox<>(TriangulationMethod.values());
    private final JCheckBox repair = new JCheckBox("Repair strokes");
    private final JComboBox<InflationKind> inflation = new JComboBox<>(InflationKind.values());
    private transient Runnable onChange = () -> { };
    private boolean updating;

    public ParameterPanel(FigureParameters initial) {
        setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
        setBorder(BorderFactory.createTitledBorder("Figure parameters"));
        elevation = new JSpinner(new SpinnerNumberModel(initial.elevation(), FigureParameters.MIN_ELEVATION,
                FigureParameters.MAX_ELEVATION, 0.1));
        elevation.setEditor(new JSpinner.NumberEditor(elevation, "0.0#"));
        roundness = new JSpinner(new SpinnerNumberModel(initial.roundness(), 0, FigureParameters.MAX_ROUNDNESS, 1));
        iterations = new JSpinner(new SpinnerNumberModel(initial.iterations(), 0, FigureParameters.MAX_ITERATIONS, 1));
        elevation.setName("elevation");
        mode.setName("elevationMode");
        roundness.setName("roundness");
        smoothing.setName("smoothing");
        iterations.setName("iterations");
        refinement.setName("refinement");
        faithful.setName("faithful");
        method.setName("triangulation");
        repair.setName("repair");
        inflation.setName("inflation");
        inflation.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index,
                    boolean selected, boolean focus) {
                return super.getListCellRendererComponent(list, value instanceof InflationKind k ? k.word() : value, index, selected, focus);
            }
        });
        elevation.setToolTipText("How far chordal points rise from the drawing plane, in mean edge lengths (thesis: 1)");
        mode.setToolTipText("thesis: mean length of the edges at a chordal point; teddy: Igarashi's mean distance to the boundary");
        roundness.setToolTipText(ROUNDNESS_TIP);
        smoothing.setToolTipText(SMOOTHING_TIP);
        iterations.setToolTipText(ITERATIONS_TIP);
        refinement.setToolTipText("Refine the figure on local quadric surfaces last (thesis Section III)");
        faithful.setToolTipText("The thesis's figure exactly, as inflated and B-spline smoothed (with its refinement);"
                + " unticked, the figure is remeshed into even, well-shaped triangles and faired");
        method.setToolTipText("exact: the constrained Delaunay triangulation; thesis: the thesis's approximate one"
                + " (each convex piece triangulated on its own, joined, no flips), as the thesis inflated it (Section II)");
        inflation.setToolTipText("chordal: the thesis's inflation along the pruned chordal axis; poisson: the stroke's inside"
                + " raised by the Poisson equation (a circle gives a sphere); mode, roundness and smoothing are the chordal one's");
        repair.setToolTipText("Trim a pen's seam overshoot and tiny corner loops; unticked, a stroke that crosses itself"
                + " is refused, as the thesis does");

        // Two rows: one would make the window far wider than its two panes.
        add(row(label("Elevation", elevation), elevation, label("Mode", mode), mode, label("Roundness", roundness), roundness,
                label("Smoothing", smoothing), smoothing, label("Iterations", iterations), iterations, refinement, faithful));
        add(row(label("Triangulation", method), method, label("Inflation", inflation), inflation, repair));
        setParameters(initial);

        elevation.addChangeListener(e -> changed());
        roundness.addChangeListener(e -> changed());
        iterations.addChangeListener(e -> changed());
        mode.addActionListener(e -> changed());
        smoothing.addActionListener(e -> changed());
        refinement.addActionListener(e -> changed());
        method.addActionListener(e -> changed());
        repair.addActionListener(e -> changed());
        inflation.addActionListener(e -> changed());
        faithful.addActionListener(e -> {
            // The thesis's route includes the refinement after the B-splines; the beautified one does without.
            updating = true;
            refinement.setSelected(faithful.isSelected());
            updating = false;
            changed();
        });
    }

    private static JPanel row(java.awt.Component... controls) {
        JPanel row = new JPanel(new FlowLayout(FlowLayout.LEFT, 8, 2));
        for (java.awt.Component c : controls) {
            row.add(c);
        }
        return row;
    }

    private static JLabel label(String text, java.awt.Component target) {
        JLabel l = new JLabel(text);
        l.setLabelFor(target);
        return l;
    }

    /**
     * The elevation mode, roundness and smoothing shape the chordal inflation only; and on the
     * default route a round chordal figure is raised from the stroke's medial radius
     * ({@link TeddyPipeline#fromMedialRadius}), which no B-spline fitting of the axis reaches,
     * so the smoothing and its iterations are greyed out there too, with a tooltip saying why.
     */
    private void enableChordalControls(FigureParameters p) {
        boolean chordal = p.inflation() == InflationKind.CHORDAL;
        boolean disc = TeddyPipeline.fromMedialRadius(p.figureOptions());
        mode.setEnabled(chordal);
        roundness.setEnabled(chordal);
        smoothing.setEnabled(chordal && !disc);
        iterations.setEnabled(chordal && !disc && p.smoothing() != Smoothing.NONE);
        smoothing.setToolTipText(disc ? FROM_MEDIAL_RADIUS : SMOOTHING_TIP);
        roundness.setToolTipText(disc ? ROUND_FROM_MEDIAL_RADIUS : ROUNDNESS_TIP);
        iterations.setToolTipText(disc ? FROM_MEDIAL_RADIUS : ITERATIONS_TIP);
    }

    private static final String ROUNDNESS_TIP = "Subdivisions of each sleeve arc: 0 is crystalline, more is plush";
    private static final String ROUND_FROM_MEDIAL_RADIUS = "0: the crystalline chordal figure; any other value: the round figure "
            + "raised from the stroke's medial radius (the number of arc points counts on the Thesis route)";
    private static final String SMOOTHING_TIP = "B-spline fitting of the chordal axis between junctions (thesis Section III)";
    private static final String ITERATIONS_TIP = "How many times the B-spline fitting is repeated";
    private static final String FROM_MEDIAL_RADIUS = "The default route raises the figure from the stroke's medial radius, "
            + "with no B-spline fitting of the axis; tick Thesis route (or set the roundness to 0) for the thesis's smoothing";

    /** Called on every change of a control (not on {@link #setParameters}). */
    public void setOnChange(Runnable r) {
        this.onChange = r;
    }

    /** The parameters the controls show. */
    public FigureParameters parameters() {
        // The spinner adds its step in binary floating point (1.0 + 4 x 0.1 = 1.4000000000000001): the
        // elevation is the value shown, to the spinner's two decimals.
        double shownElevation = Math.round(((Number) elevation.getValue()).doubleValue() * 100) / 100.0;
        return new FigureParameters(shownElevation, (ElevationMode) mode.getSelectedItem(),
                ((Number) roundness.getValue()).intValue(), (Smoothing) smoothing.getSelectedItem(),
                ((Number) iterations.getValue()).intValue(), refinement.isSelected(), faithful.isSelected(),
                (TriangulationMethod) method.getSelectedItem(), (InflationKind) inflation.getSelectedItem(), repair.isSelected());
    }

    /** Shows {@code p} in the controls without reporting a change. */
    public void setParameters(FigureParameters p) {
        updating = true;
        try {
            elevation.setValue(p.elevation());
            mode.setSelectedItem(p.elevationMode());
            roundness.setValue(p.roundness());
            smoothing.setSelectedItem(p.smoothing());
            iterations.setValue(p.iterations());
            refinement.setSelected(p.refinement());
            faithful.setSelected(p.faithful());
            method.setSelectedItem(p.method());
            repair.setSelected(p.repair());
            inflation.setSelectedItem(p.inflation());
            enableChordalControls(p);
        } finally {
            updating = false;
        }
    }

    private void changed() {
        enableChordalControls(parameters());
        if (!updating) {
            onChange.run();
        }
    }

    /** The elevation spinner, for keyboard focus and tests. */
    JSpinner elevationSpinner() {
        return elevation;
    }
}
