package org.teddyx.haptics;

import org.teddyx.falcon.Devices;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.HdalException;

/**
 * The application's haptic device, opened by name ({@code "falcon:firmware=FILE"},
 * {@code "spacemouse"}, {@code "simulated"}) with its servo thread running, and reopened on
 * request after a fault: a failed device stays failed (zero force) until it is closed and opened
 * again, which is what {@link #reconnect()} does.
 */
public final class DeviceSession implements AutoCloseable {
    private final String name;
    private HapticDevice device;

    private DeviceSession(String name, HapticDevice device) {
        this.name = name;
        this.device = device;
    }

    /** Opens the device and starts its servo thread. */
    public static DeviceSession open(String name) throws HdalException {
        HapticDevice d = HapticDevice.open(name);
        try {
            d.start();
        } catch (HdalException e) {
            d.close();
            throw e;
        }
        return new DeviceSession(name, d);
    }

    /** The device name it was opened with. */
    public String name() {
        return name;
    }

    /** The open device (a new one after each {@link #reconnect()}). */
    public synchronized HapticDevice device() {
        return device;
    }

    /** What the user should know now. */
    public synchronized DeviceStatus status() {
        return DeviceStatus.of(device.state(), Devices.failure());
    }

    /** Closes the device and opens it again by the same name. */
    public synchronized void reconnect() throws HdalException {
        device.close();
        device = HapticDevice.open(name);
        device.start();
    }

    @Override
    public synchronized void close() {
        device.close();
    }
}
