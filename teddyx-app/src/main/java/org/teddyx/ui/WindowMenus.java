package org.teddyx.ui;

import java.awt.event.ActionListener;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.EnumMap;
import java.util.Map;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.KeyStroke;
import org.teddyx.Version;
import org.teddyx.sculpt.ToolMode;
import org.teddyx.ui.StageOverlay.Stage;

/**
 * The window's menus (thesis appendix, "Running and Using TeddyX"): File (Clear Sketchpad,
 * Save/Open Stroke, Save Sketchpad as PNG, Open/Save Mesh), Triangulate (Export to OBJ), View
 * (stage overlays, reset view), Sculpt and Help; the Device menu is added by {@link DeviceControl}.
 * Each item calls the window or its {@link FileActions}; the menus hold no state of their own
 * but the check boxes'.
 */
final class WindowMenus {
    static final String CONTROLS = String.join("\n",
            "Sketchpad: press, drag and release to draw one closed stroke.",
            "  File > Clear Sketchpad (Ctrl+N) before drawing another.",
            "Mesh Viewing Pane: drag to rotate, mouse wheel to zoom, Ctrl+0 to reset the view.",
            "Ctrl+1 ... Ctrl+5: show or hide the stage overlays on the sketchpad.",
            "Ctrl+E: Triangulate > Export to OBJ.   Ctrl+O / Ctrl+S: open / save a mesh.",
            "Ctrl+Shift+O / Ctrl+Shift+S: open / save a stroke.   Ctrl+P: save the sketchpad as PNG.",
            "Device menu: feel the figure with a Falcon, the simulated Falcon, a 3D mouse or the mouse.",
            "  The cursor rests on the surface where the tool touches it; a faint ghost shows the device inside.",
            "  With the mouse: move over the view to move the cursor, wheel to push it in depth (the harder",
            "  the push, the larger the force), Ctrl+wheel to zoom.",
            "Sculpt: Ctrl+M sculpts with the mouse (left-drag carves or extrudes, right-drag turns);",
            "  a circle under the pointer shows the tool's size.",
            "  Ctrl+Shift+C / Ctrl+Shift+X carve / extrude, Ctrl+] / Ctrl+[ larger / smaller tool,",
            "  Ctrl+Shift+E saves the sculpted figure.",
            "Edit: Ctrl+K cuts with a stroke drawn across the figure (the larger part stays; Shift at the",
            "  stroke's end keeps the smaller), Ctrl+B smooths under a scribble, Ctrl+T turns the view again;",
            "  right-drag turns the figure meanwhile. The view is orthographic while cutting or smoothing.",
            "  Ctrl+U extrudes: a closed loop on the figure, then the new part's silhouette from one side of it to the other;",
            "  a silhouette kept inside the loop digs a cavity instead.",
            "  Ctrl+Z / Ctrl+Shift+Z undo / redo a sculpting stroke, a cut, a smoothing or a replacement.",
            "  Ctrl+J: add parts: each closed stroke drawn on the sketchpad beside the figure's own joins the figure",
            "  in front of it, behind it or through it (Edit > Part Depth), with a blended seam.",
            "  Replacing a sculpted figure that is not saved asks first; Ctrl+Z then brings it back.");

    private final Map<Stage, JCheckBoxMenuItem> overlayItems = new EnumMap<>(Stage.class);
    private final JCheckBoxMenuItem sculptItem = new JCheckBoxMenuItem("Sculpt with the Mouse");
    private final Map<FigureOperations.Operation, JRadioButtonMenuItem> operationItems = new EnumMap<>(FigureOperations.Operation.class);
    private final JRadioButtonMenuItem turnItem = new JRadioButtonMenuItem("Turn the View", true);
    private final JCheckBoxMenuItem addPartsItem = new JCheckBoxMenuItem("Add Parts from the Sketchpad");
    private final JMenuBar bar;

    WindowMenus(TeddyWindow window, FileActions files, SculptController sculpting) {
        bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        file.add(item("Clear Sketchpad", KeyEvent.VK_N, 0, e -> window.clearSketchpad()));
        file.addSeparator();
        file.add(item("Open Stroke...", KeyEvent.VK_O, InputEvent.SHIFT_DOWN_MASK, e -> files.openStroke()));
        file.add(item("Save Stroke...", KeyEvent.VK_S, InputEvent.SHIFT_DOWN_MASK, e -> files.saveStroke()));
        file.add(item("Save Sketchpad as PNG...", KeyEvent.VK_P, 0, e -> files.saveSketchpadPng()));
        file.addSeparator();
        file.add(item("Open Mesh...", KeyEvent.VK_O, 0, e -> files.openMesh()));
        file.add(item("Save Mesh...", KeyEvent.VK_S, 0, e -> files.saveMesh()));
        file.addSeparator();
        file.add(item("Quit", KeyEvent.VK_Q, 0, e -> window.dispose()));
        bar.add(file);
        bar.add(editMenu(window));

        JMenu triangulate = new JMenu("Triangulate");
        triangulate.setMnemonic(KeyEvent.VK_T);
        triangulate.add(item("Export to OBJ...", KeyEvent.VK_E, 0, e -> files.exportToObj()));
        bar.add(triangulate);

        JMenu view = new JMenu("View");
        view.setMnemonic(KeyEvent.VK_V);
        Sketchpad pad = window.sketchpad();
        int key = KeyEvent.VK_1;
        for (Stage s : Stage.values()) {
            JCheckBoxMenuItem toggle = new JCheckBoxMenuItem(s.title(), pad.isOverlayVisible(s));
            toggle.setAccelerator(KeyStroke.getKeyStroke(key++, InputEvent.CTRL_DOWN_MASK));
            toggle.setIcon(new SwatchIcon(Sketchpad.stageColour(s)));
            toggle.addActionListener(e -> pad.setOverlayVisible(s, toggle.isSelected()));
            overlayItems.put(s, toggle);
            view.add(toggle);
        }
        view.addSeparator();
        view.add(item("Reset View", KeyEvent.VK_0, 0, e -> {
            window.viewer().resetView();
            window.setStatus("View reset: the figure seen from three quarters above.");
        }));
        view.add(item("Front View", KeyEvent.VK_0, InputEvent.SHIFT_DOWN_MASK, e -> {
            window.viewer().frontView();
            window.setStatus("Front view: the figure as the stroke was drawn.");
        }));
        bar.add(view);
        bar.add(sculptMenu(window, files, sculpting));

        JMenu help = new JMenu("Help");
        help.setMnemonic(KeyEvent.VK_H);
        help.add(item("Controls", KeyEvent.VK_F1, -1, e -> JOptionPane.showMessageDialog(window, CONTROLS, "TeddyX controls",
                JOptionPane.INFORMATION_MESSAGE)));
        help.add(item("About TeddyX", 0, -1, e -> JOptionPane.showMessageDialog(window, "TeddyX " + Version.get()
                + "\nSketch a closed stroke, get a smooth 3D clay-like figure, feel and sculpt it."
                + "\nAfter \"Teddy\" Extended (M. B. Rudolph, 2010) and Igarashi's Teddy.", "About TeddyX",
                JOptionPane.INFORMATION_MESSAGE)));
        bar.add(help);
    }

    /** Sculpt: carve and extrude the figure on screen with the mouse; undo and redo strokes. */
    private JMenu sculptMenu(TeddyWindow window, FileActions files, SculptController sculpting) {
        JMenu sculpt = new JMenu("Sculpt");
        sculptItem.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_M, InputEvent.CTRL_DOWN_MASK));
        sculptItem.addActionListener(e -> window.setSculpting(sculptItem.isSelected()));
        sculpt.add(sculptItem);
        sculpt.addSeparator();
        ButtonGroup modes = new ButtonGroup();
        for (ToolMode m : ToolMode.values()) {
            JRadioButtonMenuItem r = new JRadioButtonMenuItem(m == ToolMode.CARVE ? "Carve" : "Extrude", m == sculpting.mode());
            r.setAccelerator(KeyStroke.getKeyStroke(m == ToolMode.CARVE ? KeyEvent.VK_C : KeyEvent.VK_X,
                    InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK));
            r.addActionListener(e -> sculpting.setMode(m));
            modes.add(r);
            sculpt.add(r);
        }
        sculpt.add(item("Larger Tool", KeyEvent.VK_CLOSE_BRACKET, 0, e -> sculpting.larger(true)));
        sculpt.add(item("Smaller Tool", KeyEvent.VK_OPEN_BRACKET, 0, e -> sculpting.larger(false)));
        sculpt.add(item("Stronger", KeyEvent.VK_CLOSE_BRACKET, InputEvent.SHIFT_DOWN_MASK, e -> sculpting.stronger(true)));
        sculpt.add(item("Weaker", KeyEvent.VK_OPEN_BRACKET, InputEvent.SHIFT_DOWN_MASK, e -> sculpting.stronger(false)));
        sculpt.addSeparator();
        sculpt.add(item("Save Sculpted Figure...", KeyEvent.VK_E, InputEvent.SHIFT_DOWN_MASK, e -> files.saveSculpted()));
        return sculpt;
    }

    /**
     * Edit: Undo and Redo (sculpting strokes, Teddy's operations and replaced figures, one
     * history), and what the left button does over the view: turn it, cut, or smooth.
     */
    private JMenu editMenu(TeddyWindow window) {
        JMenu edit = new JMenu("Edit");
        edit.setMnemonic(KeyEvent.VK_E);
        edit.add(item("Undo", KeyEvent.VK_Z, 0, e -> window.undo()));
        edit.add(item("Redo", KeyEvent.VK_Z, InputEvent.SHIFT_DOWN_MASK, e -> window.redo()));
        edit.addSeparator();
        ButtonGroup group = new ButtonGroup();
        turnItem.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_T, InputEvent.CTRL_DOWN_MASK));
        turnItem.addActionListener(e -> window.chooseOperation(null));
        group.add(turnItem);
        edit.add(turnItem);
        for (FigureOperations.Operation op : FigureOperations.Operation.values()) {
            JRadioButtonMenuItem r = new JRadioButtonMenuItem(op.title());
            r.setAccelerator(KeyStroke.getKeyStroke(switch (op) {
                case CUT -> KeyEvent.VK_K;
                case SMOOTH -> KeyEvent.VK_B;
                case EXTRUDE -> KeyEvent.VK_U;
            }, InputEvent.CTRL_DOWN_MASK));
            r.addActionListener(e -> window.chooseOperation(op));
            group.add(r);
            operationItems.put(op, r);
            edit.add(r);
        }
        edit.addSeparator();
        addPartsItem.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_J, InputEvent.CTRL_DOWN_MASK));
        addPartsItem.addActionListener(e -> window.setAddingParts(addPartsItem.isSelected()));
        edit.add(addPartsItem);
        JMenu depth = new JMenu("Part Depth");
        ButtonGroup depths = new ButtonGroup();
        String[] titles = {"In Front", "Behind", "Through"};
        org.teddyx.geometry.joining.JoinDepth[] values = {org.teddyx.geometry.joining.JoinDepth.FRONT,
            org.teddyx.geometry.joining.JoinDepth.BACK, org.teddyx.geometry.joining.JoinDepth.THROUGH};
        for (int i = 0; i < titles.length; i++) {
            org.teddyx.geometry.joining.JoinDepth d = values[i];
            JRadioButtonMenuItem r = new JRadioButtonMenuItem(titles[i], i == 0);
            r.addActionListener(e -> window.setPartDepth(d));
            depths.add(r);
            depth.add(r);
        }
        edit.add(depth);
        return edit;
    }

    /** Ticks or unticks Add Parts from the Sketchpad, when the window turned it on or off otherwise. */
    void addingPartsChosen(boolean on) {
        addPartsItem.setSelected(on);
    }

    /** Ticks the item of {@code op} ({@code null}: Turn the View), when the window chose it otherwise. */
    void operationChosen(FigureOperations.Operation op) {
        (op == null ? turnItem : operationItems.get(op)).setSelected(true);
    }

    /** A menu item; {@code modifiers} are added to Ctrl, or -1 for a bare key, and {@code key} 0 means none. */
    private static JMenuItem item(String text, int key, int modifiers, ActionListener action) {
        JMenuItem item = new JMenuItem(text);
        if (key != 0) {
            item.setAccelerator(KeyStroke.getKeyStroke(key, modifiers < 0 ? 0 : InputEvent.CTRL_DOWN_MASK | modifiers));
        }
        item.addActionListener(action);
        return item;
    }

    JMenuBar bar() {
        return bar;
    }

    JCheckBoxMenuItem sculptItem() {
        return sculptItem;
    }

    JCheckBoxMenuItem overlayItem(Stage s) {
        return overlayItems.get(s);
    }
}
