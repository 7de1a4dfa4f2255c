package org.teddyx.ui;

import java.awt.Component;
import java.util.function.Consumer;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.Timer;
import org.teddyx.haptics.DeviceSession;
import org.teddyx.haptics.DeviceStatus;

/**
 * Shows the haptic device's state in the window: the homing prompt while the Falcon is not homed,
 * and, when it fails (unplugged, stalled, sending garbage), a dialog offering to reconnect. The
 * application keeps running either way; a failed device simply sends no force.
 */
public final class DevicePrompts {
    private final DeviceSession session;
    private final Component parent;
    private final Consumer<String> status;
    private final Timer timer;
    private DeviceStatus.Kind shown;
    private boolean asking;

    /** Polls the session ten times a second on the Swing thread; status receives the line to show. */
    public DevicePrompts(DeviceSession session, Component parent, Consumer<String> status) {
        this.session = session;
        this.parent = parent;
        this.status = status;
        this.timer = new Timer(100, e -> poll());
    }

    public void start() {
        timer.start();
    }

    public void stop() {
        timer.stop();
    }

    private void poll() {
        if (asking) {
            return;
        }
        DeviceStatus s = session.status();
        if (s.kind() == shown) {
            return;
        }
        shown = s.kind();
        status.accept(s.message());
        if (s.kind() == DeviceStatus.Kind.FAILED) {
            asking = true;
            int answer = JOptionPane.showConfirmDialog(parent,
                    new JLabel("<html>" + s.message() + "<br>Reconnect it now?</html>"), "Haptic device failed",
                    JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE);
            asking = false;
            if (answer == JOptionPane.YES_OPTION) {
                try {
                    session.reconnect();
                    shown = null;
                } catch (Exception ex) {
                    status.accept("Reconnecting failed: " + ex.getMessage());
                }
            }
        }
    }
}
