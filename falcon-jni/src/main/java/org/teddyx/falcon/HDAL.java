package org.teddyx.falcon;

/**
 * The Novint Haptic Device Abstraction Layer (HDAL) over JNI. Names follow Novint's {@code hdl.h}
 * so that the thesis (Section IV), the HDAL reference and this class read side by side. Like the
 * C API these functions report failures through {@link #hdlGetError()} rather than exceptions;
 * {@link HapticDevice} is the idiomatic layer that turns them into {@link HdalException}s.
 *
 * <p>Out-parameters are arrays, as the C pointers are: {@code hdlToolPosition(double[3])}. Device
 * functions act on the current device: the one last made current on the calling thread with
 * {@link #hdlMakeCurrent}, else the one last initialized.
 *
 * <p>Devices: {@code hdlInitNamedDevice("simulated", null)} opens the simulated Falcon
 * ({@code "simulated:mass=0.2,damping=5"}, {@code "simulated:replay=track.txt"}; see
 * {@code docs/jni.md}); {@code hdlInitIndexedDevice} and {@code hdlInitDevice} open real Falcons.
 */
public final class HDAL {
    static {
        NativeLibrary.load();
    }

    private HDAL() {}

    // ---- hdl.h: servo op results, handles, buttons ----
    public static final int HDL_SERVOOP_EXIT = 0;
    public static final int HDL_SERVOOP_CONTINUE = 1;
    public static final int HDL_INVALID_HANDLE = -1;
    public static final int HDL_DEFAULT_DEVICE_ID = 0;
    public static final int HDL_BUTTON_1 = 0x1;
    public static final int HDL_BUTTON_2 = 0x2;
    public static final int HDL_BUTTON_3 = 0x4;
    public static final int HDL_BUTTON_4 = 0x8;
    public static final int HDL_BUTTON_ANY = 0xffffffff;

    // ---- hdlConstants.h: hdlGetState bits ----
    public static final int HDAL_ISREADY = 0;
    public static final int HDAL_UNINITIALIZED = 0x01;
    public static final int HDAL_SERVO_NOT_STARTED = 0x02;
    public static final int HDAL_NOT_CALIBRATED = 0x04;

    // ---- hdlErrors.h ----
    public static final int HDL_NO_ERROR = 0x0;
    public static final int HDL_ERROR_STACK_OVERFLOW = 0x01;
    public static final int HDL_ERROR_INTERNAL = 0x02;
    public static final int HDL_ERROR_INIT_FAILED = 0x10;
    public static final int HDL_INIT_INI_NOT_FOUND = 0x11;
    public static final int HDL_INIT_DEVICE_FAILURE = 0x15;
    public static final int HDL_INIT_DEVICE_ALREADY_INITED = 0x16;
    public static final int HDL_INIT_DEVICE_NOT_CONNECTED = 0x17;
    public static final int HDL_SERVO_START_ERROR = 0x18;

    // ---- hdlGetVersion requests and special answers ----
    public static final int HDL_HDAL = 0x11;
    public static final int HDL_DEVICE = 0x21;
    public static final int HDL_DEVICE_SDK = 0x22;
    public static final int HDL_DEVICE_COMMS = 0x23;
    public static final int HDL_DEVICE_OS = 0x24;
    public static final int HDL_GRIP = 0x33;
    public static final long HDL_VERSION_INVALID = -1;
    public static final long HDL_VERSION_NOT_APPLICABLE = -2;
    public static final long HDL_VERSION_UNAVAILABLE = -3;

    /** Pops the most recent error off the HDAL's error stack; {@link #HDL_NO_ERROR} when empty. */
    public static native int hdlGetError();

    /** Where the HDAL looks for its configuration; no driver reads a configuration file yet. */
    public static void hdlSetConfigPath(String path) {
        configPath = path;
    }

    private static volatile String configPath;

    /** Opens device {@code deviceId} of the default kind (the real Falcon); deprecated in HDAL too. */
    @Deprecated
    public static int hdlInitDevice(int deviceId) {
        return hdlInitIndexedDevice(deviceId, configPath);
    }

    /** Opens the device named {@code name} ({@code null}: the first Falcon); its handle, or {@code HDL_INVALID_HANDLE}. */
    public static native int hdlInitNamedDevice(String name, String configPath);

    /** Opens the {@code index}-th connected Falcon; its handle, or {@code HDL_INVALID_HANDLE}. */
    public static native int hdlInitIndexedDevice(int index, String configPath);

    /** How many Falcons are connected. */
    public static native int hdlCountDevices();

    /** Starts the servo thread (a no-op when it runs); needs an initialized device. */
    public static native void hdlStart();

    /** Stops the servo thread and waits for it to end; servo ops stay, and run again after {@code hdlStart}. */
    public static native void hdlStop();

    /** {@link #HDAL_ISREADY}, or a combination of the {@code HDAL_*} state bits, for the current device. */
    public static native int hdlGetState();

    /** Closes a device; closing the last one also stops the servo thread and frees every servo op. */
    public static native void hdlUninitDevice(int handle);

    /** Makes a device current for the calling thread. */
    public static native void hdlMakeCurrent(int handle);

    /** The workspace box in metres: minx, miny, minz, maxx, maxy, maxz. */
    public static native void hdlDeviceWorkspace(double[] workspace);

    /** The device's model name. */
    public static native String hdlDeviceModel();

    /** Commands a force in newtons, sent at the end of the current servo tick (clamped to the device's maximum). */
    public static native void hdlSetToolForce(double[] force);

    /** The tool position in metres, as read at the start of the current servo tick. */
    public static native void hdlToolPosition(double[] position);

    /** The tool orientation, a column-major 4x4 matrix; the Falcon's grip never turns: the identity. */
    public static native void hdlToolOrientation_SQ(double[] orientation);

    /** Whether any button is down, in {@code button[0]}. */
    public static native void hdlToolButton(boolean[] button);

    /** The button bits ({@code HDL_BUTTON_*}), in {@code buttons[0]}. */
    public static native void hdlToolButtons(int[] buttons);

    /**
     * Registers a servo op and returns its handle (also stored in {@code op.handle}). A
     * non-blocking op runs every tick until it returns {@link #HDL_SERVOOP_EXIT} or is destroyed;
     * a blocking op runs once on the servo thread while this call waits, and this returns after it
     * ran, or {@code HDL_INVALID_HANDLE} with an error if it did not within the timeout, threw, or
     * there is no servo thread to run it. The Java form of HDAL's
     * {@code hdlCreateServoOp(HDLServoOp pServoOp, void *pParam, bool bBlocking)}: the parameter
     * travels in {@link ServoOp#params}.
     */
    public static native int hdlCreateServoOp(ServoOp op, boolean blocking);

    /** Removes a servo op: after this returns it is never started again (a call in progress finishes). */
    public static native void hdlDestroyServoOp(int handle);

    /**
     * The version info for {@code request} ({@link #HDL_HDAL}: this HDAL; {@link #HDL_DEVICE} and
     * the other device requests: the current device's) in {@code versionInfo[0]}, and true; or an
     * {@code HDL_VERSION_*} answer there, and false: {@link #HDL_VERSION_NOT_APPLICABLE} for the
     * simulated device, {@link #HDL_VERSION_UNAVAILABLE} for a real one (its driver does not read
     * them), {@link #HDL_VERSION_INVALID} without a device or for an unknown request. As in HDAL,
     * the info is opaque: take it apart with {@link #HDL_MAJOR_VERSION}, {@link #HDL_MINOR_VERSION}
     * and {@link #HDL_BUILD_VERSION}.
     */
    public static native boolean hdlGetVersion(int request, long[] versionInfo);

    /** The major component of an {@link #hdlGetVersion} info; of an {@code HDL_VERSION_*} answer, that answer. */
    public static native int HDL_MAJOR_VERSION(long versionInfo);

    /** The minor component of an {@link #hdlGetVersion} info; of an {@code HDL_VERSION_*} answer, that answer. */
    public static native int HDL_MINOR_VERSION(long versionInfo);

    /** The build component of an {@link #hdlGetVersion} info; of an {@code HDL_VERSION_*} answer, that answer. */
    public static native long HDL_BUILD_VERSION(long versionInfo);

    /** Seconds on a monotonic clock, the clock the servo thread ticks on. */
    public static native double hdluGetSystemTime();

    /**
     * The 4x4 column-major transform that maps the haptic workspace onto the application's
     * workspace (both as minx, miny, minz, maxx, maxy, maxz): each axis scaled and translated so
     * that the boxes coincide, or, with {@code uniformScale}, scaled by the smallest of the three
     * ratios and centred, so that shapes keep their proportions.
     */
    public static void hdluGenerateHapticToAppWorkspaceTransform(double[] hapticWorkspace, double[] appWorkspace,
                                                                 boolean uniformScale, double[] transform) {
        try {
            Workspace.of(hapticWorkspace).transformTo(Workspace.of(appWorkspace), uniformScale, transform);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("hdluGenerateHapticToAppWorkspaceTransform: " + e.getMessage(), e);
        }
    }

    /**
     * Describes the loaded native library: its version and the libusb and hidapi versions it
     * runs with, e.g. {@code "falconjni 0.1.0 (libusb 1.0.26, hidapi 0.13.1)"}.
     */
    public static native String nativeLibraryVersion();

    /** Prints the native library's description: {@code java -jar falcon-jni.jar}. */
    public static void main(String[] args) {
        System.out.println(nativeLibraryVersion());
    }
}
