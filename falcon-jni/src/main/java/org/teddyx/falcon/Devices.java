package org.teddyx.falcon;

import java.util.ArrayList;
import java.util.List;

/** The devices the HDAL can open now, and why the current one failed. */
public final class Devices {
    static {
        NativeLibrary.load();
    }

    private Devices() {}

    /** One device: the name {@link HDAL#hdlInitNamedDevice} takes, its model, and its state in words. */
    public record Entry(String name, String model, String state) { }

    /** Every device found: the simulated one, each Falcon (opened briefly to read its state), each 3D mouse. */
    public static List<Entry> all() {
        List<Entry> out = new ArrayList<>();
        for (String line : list()) {
            String[] f = line.split("\t", 3);
            out.add(new Entry(f[0], f.length > 1 ? f[1] : "", f.length > 2 ? f[2] : ""));
        }
        return out;
    }

    private static native String[] list();

    /**
     * Why the current device has failed (unplugged, stalled, sending garbage), or {@code null}
     * while it works. A failed device gets zero force until it is closed and opened again.
     */
    public static native String failure();
}
