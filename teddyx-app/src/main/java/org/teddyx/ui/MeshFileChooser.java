package org.teddyx.ui;

import java.awt.Component;
import java.awt.GridLayout;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JComboBox;
import javax.swing.filechooser.FileFilter;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFormat;

/**
 * The window's file dialogs for meshes: Open takes OBJ, PLY and STL; Save offers the three as
 * filters, and beside them the export's size (the longest side in the file's units, millimetres
 * for STL, from a list; the first entry keeps the figure's) and, for OBJ, whether the vertex colours go on its
 * {@code v} lines. The format is the chosen filter's, or the typed name's extension.
 */
final class MeshFileChooser {
    /** A save answer: where, and how the figure is exported there. */
    record Choice(Path path, MeshExport export) { }

    /** The longest sides offered (the first keeps the figure's size); any other is {@code --size} on the command line. */
    static final String[] SIZES = {"keep the size", "10", "20", "50", "80", "100", "150", "200", "300", "500"};

    private static final FileNameExtensionFilter ANY = new FileNameExtensionFilter("Meshes (*.obj, *.ply, *.stl)", "obj", "ply", "stl");

    private File lastDirectory;

    /** The mesh file to open, or null when the dialog was cancelled. */
    Path open(Component parent) {
        JFileChooser chooser = chooser("Open Mesh");
        chooser.setFileFilter(ANY);
        if (chooser.showOpenDialog(parent) != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
            return null;
        }
        lastDirectory = chooser.getSelectedFile().getAbsoluteFile().getParentFile();
        return chooser.getSelectedFile().toPath().toAbsolutePath();
    }

    /**
     * Where and how to save, or null when cancelled.
     *
     * @param fromSketch the figure was made from a sketch (see {@link MeshExport#fromSketch})
     */
    Choice save(Component parent, String title, boolean fromSketch) {
        JFileChooser chooser = chooser(title);
        chooser.removeChoosableFileFilter(chooser.getAcceptAllFileFilter());
        FileFilter[] filters = new FileFilter[MeshFormat.values().length];
        for (MeshFormat f : MeshFormat.values()) {
            filters[f.ordinal()] = new FileNameExtensionFilter(describe(f), f.extension());
            chooser.addChoosableFileFilter(filters[f.ordinal()]);
        }
        chooser.setFileFilter(filters[MeshFormat.OBJ.ordinal()]);
        // A choice, not a text field: the dialog's own file name field stays the only one in it.
        JComboBox<String> size = new JComboBox<>(SIZES);
        size.setName("export-size");
        JCheckBox objColors = new JCheckBox("OBJ: vertex colours");
        objColors.setName("export-obj-colors");
        JPanel accessory = new JPanel(new GridLayout(0, 1, 2, 2));
        accessory.setBorder(BorderFactory.createTitledBorder("Export"));
        accessory.add(new JLabel("Longest side (STL: mm)"));
        accessory.add(size);
        accessory.add(objColors);
        chooser.setAccessory(accessory);
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
            return null;
        }
        File f = chooser.getSelectedFile();
        lastDirectory = f.getAbsoluteFile().getParentFile();
        MeshFormat format = MeshFormat.OBJ;
        for (MeshFormat m : MeshFormat.values()) {
            if (chooser.getFileFilter() == filters[m.ordinal()]) {
                format = m;
            }
        }
        format = MeshFormat.ofFile(f.toPath(), format); // a typed extension wins over the filter
        if (!f.getName().contains(".")) {
            f = new File(f.getPath() + "." + format.extension());
        }
        double longest = Double.NaN;
        if (size.getSelectedIndex() > 0) {
            longest = Double.parseDouble((String) size.getSelectedItem());
        }
        Path p = f.toPath().toAbsolutePath();
        if (Files.exists(p) && JOptionPane.showConfirmDialog(parent, p + " exists. Replace it?", title,
                JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
            return null;
        }
        MeshExport export = new MeshExport(format, format == MeshFormat.OBJ && objColors.isSelected(), longest, fromSketch);
        return new Choice(p, export);
    }

    private JFileChooser chooser(String title) {
        JFileChooser chooser = new JFileChooser(lastDirectory);
        chooser.setDialogTitle(title);
        return chooser;
    }

    private static String describe(MeshFormat f) {
        return switch (f) {
            case OBJ -> "Wavefront OBJ (*.obj)";
            case PLY -> "PLY with vertex colours (*.ply)";
            case STL -> "STL for 3D printing, millimetres (*.stl)";
        };
    }
}
