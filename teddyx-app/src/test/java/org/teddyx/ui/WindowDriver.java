package org.teddyx.ui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dialog;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.BooleanSupplier;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JList;
import javax.swing.JOptionPane;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import javax.swing.plaf.basic.ComboPopup;
import org.teddyx.samples.SampleFigure;

/** Drives the real window as a person would: the mouse and the keyboard through java.awt.Robot. */
final class WindowDriver {
    /**
     * How long a condition may take before the test fails: only a bound for a window that is
     * stuck, never a measure of speed, so as long as the native tests' awaits. On a loaded 2-core
     * machine a build of the beautified figure, its upload and the frames after it took more
     * than the 20 s this once was.
     */
    private static final long TIMEOUT_MS = 60_000;

    final Robot robot;

    WindowDriver() throws Exception {
        robot = new Robot();
        robot.setAutoDelay(4);
        robot.setAutoWaitForIdle(false);
    }

    /** Evaluates {@code c} on the Event Dispatch Thread. */
    /** The window on the built-in sample, at the screen's corner, once it has drawn its first frame. */
    static TeddyWindow openOnSample(FigurePipeline pipeline) throws Exception {
        TeddyWindow window = onEdt(() -> {
            TeddyWindow w = new TeddyWindow(pipeline, new JsonStrokeFiles(), SampleFigure.mesh());
            w.setLocation(0, 0);
            w.setVisible(true);
            return w;
        });
        await("the window's first frame", () -> window.isShowing() && window.viewer().framesDrawn() > 0);
        return window;
    }

    /**
     * An empty folder for {@code info}'s test's files and screenshots, under target/ui-test: a
     * file left from an earlier run would bring up "Replace it?".
     */
    static java.nio.file.Path freshFolder(org.junit.jupiter.api.TestInfo info) throws java.io.IOException {
        java.nio.file.Path out = java.nio.file.Path.of("target", "ui-test", info.getTestMethod().orElseThrow().getName()).toAbsolutePath();
        if (java.nio.file.Files.exists(out)) {
            try (java.util.stream.Stream<java.nio.file.Path> old = java.nio.file.Files.walk(out)) {
                for (java.nio.file.Path p : old.sorted(java.util.Comparator.reverseOrder()).toList()) {
                    java.nio.file.Files.delete(p);
                }
            }
        }
        java.nio.file.Files.createDirectories(out);
        return out;
    }

    /** Disposes of a window a test opened; nothing when it never opened. */
    static void close(TeddyWindow window) throws Exception {
        if (window != null) {
            onEdt(() -> {
                window.dispose();
                return null;
            });
        }
    }

    /**
     * Keys go to the focused window: clicks a spot of it that does nothing (the parameter panel's
     * border) until it has the focus, as a person would click again when a click lands while the
     * window is still being mapped; the pointer stays there.
     */
    void focus(TeddyWindow window) throws Exception {
        Point p = onScreen(window.parameterPanel(), 3, 3);
        for (int tries = 0; !WindowDriver.<Boolean>onEdt(window::isFocused); tries++) {
            if (tries >= 40) {
                throw new AssertionError("the window never took the keyboard focus");
            }
            robot.mouseMove(p.x, p.y);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            for (int i = 0; i < 20 && !WindowDriver.<Boolean>onEdt(window::isFocused); i++) {
                Thread.sleep(25);
            }
        }
    }

    static <T> T onEdt(Callable<T> c) throws Exception {
        Object[] out = new Object[1];
        Exception[] err = new Exception[1];
        SwingUtilities.invokeAndWait(() -> {
            try {
                out[0] = c.call();
            } catch (Exception e) {
                err[0] = e;
            }
        });
        if (err[0] != null) {
            throw err[0];
        }
        @SuppressWarnings("unchecked")
        T t = (T) out[0];
        return t;
    }

    /** Waits until {@code condition}, evaluated on the Event Dispatch Thread, holds. */
    static void await(String what, BooleanSupplier condition) throws Exception {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!WindowDriver.<Boolean>onEdt(condition::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(25);
        }
    }

    static Point onScreen(Component c, double x, double y) throws Exception {
        Point p = onEdt(c::getLocationOnScreen);
        return new Point((int) Math.round(p.x + x), (int) Math.round(p.y + y));
    }

    /** Presses at the first pad point, drags through the others and releases; points in the component's pixels. */
    void drag(Component c, double[] xy) throws Exception {
        drag(c, xy, InputEvent.BUTTON1_DOWN_MASK);
    }

    /** The same with the right button (which turns the view while a stroke operation is chosen). */
    void rightDrag(Component c, double[] xy) throws Exception {
        drag(c, xy, InputEvent.BUTTON3_DOWN_MASK);
    }

    private void drag(Component c, double[] xy, int button) throws Exception {
        Point p = onScreen(c, xy[0], xy[1]);
        robot.mouseMove(p.x, p.y);
        robot.waitForIdle();
        robot.mousePress(button);
        for (int i = 2; i < xy.length; i += 2) {
            p = onScreen(c, xy[i], xy[i + 1]);
            robot.mouseMove(p.x, p.y);
            robot.delay(6);
        }
        robot.mouseRelease(button);
        robot.waitForIdle();
    }

    void click(Component c) throws Exception {
        Rectangle r = onEdt(() -> new Rectangle(c.getLocationOnScreen(), c.getSize()));
        robot.mouseMove(r.x + r.width / 2, r.y + r.height / 2);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /** Opens {@code combo}'s list with a click and clicks {@code item} in it, as a person picks a choice. */
    void choose(JComboBox<?> combo, Object item) throws Exception {
        click(combo);
        JList<?> list = onEdt(() -> ((ComboPopup) combo.getUI().getAccessibleChild(combo, 0)).getList());
        await("the list of " + combo.getName(), () -> combo.isPopupVisible() && list.isShowing());
        Rectangle cell = onEdt(() -> {
            for (int i = 0; i < combo.getItemCount(); i++) {
                if (combo.getItemAt(i).equals(item)) {
                    return list.getCellBounds(i, i);
                }
            }
            throw new AssertionError("no " + item + " in " + combo.getName());
        });
        Point p = onScreen(list, cell.getCenterX(), cell.getCenterY());
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        await(combo.getName() + " showing " + item, () -> !combo.isPopupVisible() && item.equals(combo.getSelectedItem()));
    }

    /** Ctrl plus {@code key} (and Shift when asked): the window's accelerators. */
    void ctrl(int key, boolean shift) {
        robot.keyPress(KeyEvent.VK_CONTROL);
        if (shift) {
            robot.keyPress(KeyEvent.VK_SHIFT);
        }
        robot.keyPress(key);
        robot.keyRelease(key);
        if (shift) {
            robot.keyRelease(KeyEvent.VK_SHIFT);
        }
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
    }

    void key(int key) {
        robot.keyPress(key);
        robot.keyRelease(key);
        robot.waitForIdle();
    }

    /** Types {@code text} on a US keyboard layout, as Xvfb has. */
    void type(String text) {
        for (char ch : text.toCharArray()) {
            int code;
            boolean shift = false;
            if (ch >= 'a' && ch <= 'z') {
                code = KeyEvent.VK_A + (ch - 'a');
            } else if (ch >= 'A' && ch <= 'Z') {
                code = KeyEvent.VK_A + (ch - 'A');
                shift = true;
            } else if (ch >= '0' && ch <= '9') {
                code = KeyEvent.VK_0 + (ch - '0');
            } else {
                switch (ch) {
                    case '/' -> code = KeyEvent.VK_SLASH;
                    case '.' -> code = KeyEvent.VK_PERIOD;
                    case '-' -> code = KeyEvent.VK_MINUS;
                    case '_' -> {
                        code = KeyEvent.VK_MINUS;
                        shift = true;
                    }
                    case ' ' -> code = KeyEvent.VK_SPACE;
                    case ':' -> {
                        code = KeyEvent.VK_SEMICOLON;
                        shift = true;
                    }
                    case '+' -> {
                        code = KeyEvent.VK_EQUALS;
                        shift = true;
                    }
                    case '=' -> code = KeyEvent.VK_EQUALS;
                    case ',' -> code = KeyEvent.VK_COMMA;
                    default -> throw new IllegalArgumentException("cannot type '" + ch + "' in " + text);
                }
            }
            if (shift) {
                robot.keyPress(KeyEvent.VK_SHIFT);
            }
            robot.keyPress(code);
            robot.keyRelease(code);
            if (shift) {
                robot.keyRelease(KeyEvent.VK_SHIFT);
            }
        }
        robot.waitForIdle();
    }

    /** The showing modal dialog holding a component of {@code type}, once one appears. */
    static Dialog awaitDialogWith(Class<? extends Component> type) throws Exception {
        Dialog[] found = new Dialog[1];
        await("a dialog with a " + type.getSimpleName(), () -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof Dialog d && d.isShowing() && !find(d, type).isEmpty()) {
                    found[0] = d;
                    return true;
                }
            }
            return false;
        });
        return found[0];
    }

    /** In the open file dialog, types {@code path} into the file name field like a person and presses Enter. */
    void chooseFile(java.nio.file.Path path) throws Exception {
        Dialog d = awaitDialogWith(JFileChooser.class);
        JTextField name = onEdt(() -> find(d, JTextField.class).get(0));
        // A click that lands while the window manager is still placing the dialog is lost; click
        // again, as a person would, until the field has the keyboard focus.
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!WindowDriver.<Boolean>onEdt(name::isFocusOwner)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for the file name field to have the keyboard focus");
            }
            if (WindowDriver.<Boolean>onEdt(name::isShowing)) {
                click(name);
            }
            for (int i = 0; i < 40 && !WindowDriver.<Boolean>onEdt(name::isFocusOwner); i++) {
                Thread.sleep(25);
            }
        }
        ctrl(KeyEvent.VK_A, false);
        type(path.toAbsolutePath().toString());
        key(KeyEvent.VK_ENTER);
        await("the file dialog to close", () -> !d.isShowing());
    }

    /** The message of the showing option pane (an error dialog), after which Enter closes it. */
    String dismissMessage() throws Exception {
        Dialog d = awaitDialogWith(JOptionPane.class);
        String text = onEdt(() -> String.valueOf(find(d, JOptionPane.class).get(0).getMessage()));
        // As with the file dialog: if the dialog has not taken the focus, click on it.
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!WindowDriver.<Boolean>onEdt(d::isFocused)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for the dialog to take the keyboard focus");
            }
            for (int i = 0; i < 40 && !WindowDriver.<Boolean>onEdt(d::isFocused); i++) {
                Thread.sleep(25);
            }
            if (!WindowDriver.<Boolean>onEdt(d::isFocused) && WindowDriver.<Boolean>onEdt(d::isShowing)) {
                click(onEdt(() -> find(d, JOptionPane.class).get(0)));
            }
        }
        key(KeyEvent.VK_ENTER);
        await("the message dialog to close", () -> !d.isShowing());
        return text;
    }

    /** Clicks {@code menuText} in {@code frame}'s menu bar, then its item {@code itemText}, as a person does. */
    void menu(javax.swing.JFrame frame, String menuText, String itemText) throws Exception {
        javax.swing.JMenu m = onEdt(() -> {
            for (int i = 0; i < frame.getJMenuBar().getMenuCount(); i++) {
                if (frame.getJMenuBar().getMenu(i).getText().equals(menuText)) {
                    return frame.getJMenuBar().getMenu(i);
                }
            }
            throw new AssertionError("no menu " + menuText);
        });
        click(m);
        javax.swing.JMenuItem item = onEdt(() -> {
            for (Component c : m.getMenuComponents()) {
                if (c instanceof javax.swing.JMenuItem i && i.getText().equals(itemText)) {
                    return i;
                }
            }
            throw new AssertionError("no item " + itemText + " in " + menuText);
        });
        await(itemText + " showing", item::isShowing);
        click(item);
    }

    /** In the showing option dialog, clicks the button labelled {@code text}; returns the dialog's message. */
    String answer(String text) throws Exception {
        Dialog d = awaitDialogWith(JOptionPane.class);
        String message = onEdt(() -> String.valueOf(find(d, JOptionPane.class).get(0).getMessage()));
        javax.swing.JButton button = onEdt(() -> find(d, javax.swing.JButton.class).stream().filter(b -> text.equals(b.getText()))
                .findFirst().orElseThrow(() -> new AssertionError("no button " + text + " in the dialog: " + message)));
        await("the button " + text + " showing", button::isShowing);
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        for (int tries = 0; WindowDriver.<Boolean>onEdt(d::isShowing); tries++) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out clicking " + text);
            }
            if (tries < 10) {
                // A click that lands while the dialog is being placed, or while the X server (with no
                // window manager to keep a modal dialog on top) stacks the frame over it, is lost:
                // bring the dialog to the front and click again.
                onEdt(() -> {
                    d.toFront();
                    return null;
                });
                click(button);
            } else {
                // The pointer cannot reach it: press it as the keyboard would, so the test still
                // proves what the window does with the answer rather than where X put the dialog.
                onEdt(() -> {
                    button.doClick();
                    return null;
                });
            }
            for (int i = 0; i < 20 && WindowDriver.<Boolean>onEdt(d::isShowing); i++) {
                Thread.sleep(25);
            }
        }
        return message;
    }

    /** Pad points of an ellipse about the pad's centre that stops just short of its start (the stroke closes itself). */
    static double[] ellipse(Component pad, double rx, double ry, int points) throws Exception {
        int w = onEdt(pad::getWidth), h = onEdt(pad::getHeight);
        double[] xy = new double[2 * points];
        for (int i = 0; i < points; i++) {
            double a = 2 * Math.PI * i / points * 0.97;
            xy[2 * i] = Math.round(w / 2.0 + rx * Math.cos(a));
            xy[2 * i + 1] = Math.round(h / 2.0 + ry * Math.sin(a));
        }
        return xy;
    }

    static <T extends Component> List<T> find(Container root, Class<T> type) {
        List<T> out = new ArrayList<>();
        for (Component c : root.getComponents()) {
            if (type.isInstance(c)) {
                out.add(type.cast(c));
            }
            if (c instanceof Container k) {
                out.addAll(find(k, type));
            }
        }
        return out;
    }

    /** What is on screen over {@code c}, as a person sees it. */
    BufferedImage capture(Component c) throws Exception {
        robot.waitForIdle();
        Rectangle r = onEdt(() -> new Rectangle(c.getLocationOnScreen(), c.getSize()));
        return robot.createScreenCapture(r);
    }
}
