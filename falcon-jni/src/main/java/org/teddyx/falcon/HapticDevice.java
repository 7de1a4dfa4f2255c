package org.teddyx.falcon;

/**
 * An open HDAL device and its native servo loop, the idiomatic face of {@link HDAL}: failures are
 * {@link HdalException}s, capabilities are a value, and closing (try-with-resources) uninitializes
 * the device, which for the last one also stops the servo thread and frees every servo op.
 *
 * <pre>{@code
 * try (HapticDevice falcon = HapticDevice.open("simulated")) {
 *     falcon.start();
 *     falcon.createServoOp(new ServoOp() {
 *         final double[] p = new double[3], f = new double[3];
 *         public int doIt() {
 *             falcon.toolPosition(p);
 *             f[1] = p[1] < 0 ? -1000 * p[1] : 0;   // a floor at y = 0
 *             falcon.setToolForce(f);
 *             return HDAL.HDL_SERVOOP_CONTINUE;
 *         }
 *     }, false);
 * }
 * }</pre>
 *
 * <p>Each call makes this device current on the calling thread first, so several devices can be
 * used from several threads.
 */
public final class HapticDevice implements ServoLoop, AutoCloseable {
    /** Out-parameter for hdlToolButtons, one per thread, so a servo op's call allocates nothing. */
    private static final ThreadLocal<int[]> BUTTONS = ThreadLocal.withInitial(() -> new int[1]);

    private final int handle;
    private final DeviceCapabilities capabilities;
    private volatile boolean closed;

    private HapticDevice(int handle) {
        this.handle = handle;
        HDAL.hdlMakeCurrent(handle);
        double[] workspace = new double[6];
        HDAL.hdlDeviceWorkspace(workspace);
        double[] limits = new double[3];
        HdalExtensions.deviceLimits(limits);
        this.capabilities = new DeviceCapabilities(HDAL.hdlDeviceModel(), Workspace.of(workspace),
                limits[0], limits[1], limits[2]);
    }

    /**
     * Opens a device by name: {@code "simulated"} (options after a colon, e.g.
     * {@code "simulated:replay=track.txt"}) or {@code "falcon"}.
     */
    public static HapticDevice open(String name) throws HdalException {
        int handle = HDAL.hdlInitNamedDevice(name, null);
        if (handle == HDAL.HDL_INVALID_HANDLE) {
            throw HdalException.pop("hdlInitNamedDevice");
        }
        return new HapticDevice(handle);
    }

    /** Opens the {@code index}-th connected Falcon. */
    public static HapticDevice openIndexed(int index) throws HdalException {
        int handle = HDAL.hdlInitIndexedDevice(index, null);
        if (handle == HDAL.HDL_INVALID_HANDLE) {
            throw HdalException.pop("hdlInitIndexedDevice");
        }
        return new HapticDevice(handle);
    }

    /** The HDAL handle of this device. */
    public int handle() {
        return handle;
    }

    /** Starts the servo thread (shared by every open device); a no-op when it runs. */
    public void start() throws HdalException {
        current();
        HDAL.hdlStart();
        if ((HDAL.hdlGetState() & HDAL.HDAL_SERVO_NOT_STARTED) != 0) {
            throw HdalException.pop("hdlStart");
        }
    }

    /** Stops the servo thread and waits for it; ops stay and run again after {@link #start()}. */
    public void stop() {
        HDAL.hdlStop();
    }

    /**
     * {@link HDAL#HDAL_ISREADY} or the {@code HDAL_*} state bits. Takes no Java lock, so a servo
     * op may call it while another thread closes the device (which waits for the servo thread).
     */
    @Override
    public int state() {
        if (closed) {
            return HDAL.HDAL_UNINITIALIZED;
        }
        HDAL.hdlMakeCurrent(handle);
        return HDAL.hdlGetState();
    }

    @Override
    public DeviceCapabilities capabilities() {
        return capabilities;
    }

    @Override
    public int createServoOp(ServoOp op, boolean blocking) throws HdalException {
        current();
        int h = HDAL.hdlCreateServoOp(op, blocking);
        if (h == HDAL.HDL_INVALID_HANDLE) {
            throw HdalException.pop("hdlCreateServoOp");
        }
        return h;
    }

    @Override
    public void destroyServoOp(int opHandle) {
        HDAL.hdlDestroyServoOp(opHandle);
    }

    @Override
    public void toolPosition(double[] out) {
        HDAL.hdlMakeCurrent(handle);
        HDAL.hdlToolPosition(out);
    }

    @Override
    public int toolButtons() {
        HDAL.hdlMakeCurrent(handle);
        int[] buttons = BUTTONS.get();
        HDAL.hdlToolButtons(buttons);
        return buttons[0];
    }

    @Override
    public void setToolForce(double[] force) {
        HDAL.hdlMakeCurrent(handle);
        HDAL.hdlSetToolForce(force);
    }

    /** Uninitializes the device (zero force first); closing twice is harmless. */
    @Override
    public synchronized void close() {
        if (!closed) {
            closed = true;
            HDAL.hdlUninitDevice(handle);
        }
    }

    private void current() throws HdalException {
        if (closed) {
            throw new HdalException(HDAL.HDL_ERROR_INTERNAL, "device " + handle + " is closed");
        }
        HDAL.hdlMakeCurrent(handle);
    }
}
