package org.teddyx.ui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import javax.swing.JComponent;
import org.teddyx.render.HapticCursorRenderer;
import org.teddyx.render.CursorSnapshot;

/** The current haptic force as a bar against the device's maximum, with its value in newtons. */
final class ForceGauge extends JComponent {
    private static final long serialVersionUID = 1L;

    private transient CursorSnapshot view;

    ForceGauge() {
        setPreferredSize(new Dimension(220, 18));
        setToolTipText("The force the haptic device pushes with, against its maximum");
    }

    void setView(CursorSnapshot v) {
        this.view = v;
        repaint();
    }

    /** The text the gauge shows, for tests and screen readers. */
    String text() {
        return view == null ? "no haptic cursor" : String.format("force %.2f N of %.1f N", view.forceMagnitude(), view.maxForce());
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g;
        g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        int w = getWidth(), h = getHeight();
        int bar = Math.min(160, Math.max(40, w / 2));
        g2.setColor(new Color(225, 228, 235));
        g2.fillRect(0, 3, bar, h - 6);
        if (view != null) {
            float[] c = HapticCursorRenderer.FORCE;
            g2.setColor(new Color(c[0], c[1], c[2]));
            g2.fillRect(0, 3, (int) Math.round(bar * Math.min(1, view.forceMagnitude() / view.maxForce())), h - 6);
        }
        g2.setColor(Color.DARK_GRAY);
        g2.drawRect(0, 3, bar - 1, h - 7);
        g2.drawString(text(), bar + 6, h - 5);
    }
}
