package org.teddyx.ui;

import java.awt.BorderLayout;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.BorderFactory;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JSplitPane;
import javax.swing.KeyStroke;
import javax.swing.WindowConstants;
import org.teddyx.Version;
import org.teddyx.mesh.TriangleMesh;

/** The TeddyX window: the sketchpad on the left, the mesh viewing pane on the right, a status bar. */
public final class TeddyWindow extends JFrame {
    private static final long serialVersionUID = 1L;

    private final Sketchpad sketchpad = new Sketchpad();
    private final MeshViewPane viewer;
    private final JLabel status = new JLabel(" ");

    public TeddyWindow(TriangleMesh initialFigure) {
        super("TeddyX " + Version.get());
        viewer = new MeshViewPane(initialFigure);
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);

        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, sketchpad, viewer);
        split.setResizeWeight(0.5);
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
        setJMenuBar(menus());

        sketchpad.setStrokeListener(points -> setStatus("stroke of " + points.size() + " points"));
        setStatus("Draw a closed stroke in the sketchpad. Showing the sample figure: " + initialFigure);
        pack();
        setLocationByPlatform(true);
    }

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        JMenuItem clear = new JMenuItem("Clear Sketchpad");
        clear.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_N, InputEvent.CTRL_DOWN_MASK));
        clear.addActionListener(e -> {
            sketchpad.clear();
            setStatus("Sketchpad cleared");
        });
        JMenuItem quit = new JMenuItem("Quit");
        quit.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_Q, InputEvent.CTRL_DOWN_MASK));
        quit.addActionListener(e -> dispose());
        file.add(clear);
        file.addSeparator();
        file.add(quit);
        bar.add(file);
        return bar;
    }

    public void setStatus(String text) {
        status.setText(text);
    }

    public Sketchpad sketchpad() {
        return sketchpad;
    }

    public MeshViewPane viewer() {
        return viewer;
    }
}
