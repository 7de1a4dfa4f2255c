package org.teddyx.feel;

import java.util.Arrays;
import java.util.stream.Collectors;
import org.teddyx.io.Quoted;

/**
 * The devices a user can feel the figure with: the thesis's Novint Falcon, the simulated Falcon
 * (for everyone without one), a HID 3D mouse (position only), or the plain mouse (the cursor moves
 * in the view plane, the wheel moves it in depth; the force is computed and shown, never output).
 */
public enum DeviceKind {
    FALCON("falcon", "Novint Falcon"),
    SIMULATED("simulated", "Simulated Falcon"),
    SPACEMOUSE("spacemouse", "3D mouse"),
    MOUSE("mouse", "Mouse");

    private final String word;
    private final String title;

    DeviceKind(String word, String title) {
        this.word = word;
        this.title = title;
    }

    /** The name on the command line ({@code --device}), in the remembered choice, and the HDAL's device name. */
    public String word() {
        return word;
    }

    /** The name in the Device menu. */
    public String title() {
        return title;
    }

    /** Whether the HDAL drives it (a native servo thread); the plain mouse is pure Java. */
    public boolean isNative() {
        return this != MOUSE;
    }

    /** The kind named {@code word} (options after a colon are the device's own); the message lists the valid names otherwise. */
    public static DeviceKind parse(String word) {
        String name = word.contains(":") ? word.substring(0, word.indexOf(':')) : word;
        for (DeviceKind k : values()) {
            if (k.word.equals(name)) {
                return k;
            }
        }
        throw new IllegalArgumentException("unknown device " + Quoted.of(word) + "; expected one of "
                + Arrays.stream(values()).map(DeviceKind::word).collect(Collectors.joining(", ")));
    }
}
