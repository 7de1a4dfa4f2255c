package org.teddyx.ui;

import java.awt.Color;
import java.awt.Component;
import java.awt.Graphics;
import javax.swing.Icon;

/** A small square of a stage's overlay colour, beside its View menu item. */
final class SwatchIcon implements Icon {
    private final Color colour;

    SwatchIcon(Color colour) {
        this.colour = colour;
    }

    @Override
    public void paintIcon(Component c, Graphics g, int x, int y) {
        g.setColor(colour);
        g.fillRect(x, y + 1, 10, 10);
        g.setColor(Color.DARK_GRAY);
        g.drawRect(x, y + 1, 9, 9);
    }

    @Override
    public int getIconWidth() {
        return 12;
    }

    @Override
    public int getIconHeight() {
        return 12;
    }
}
