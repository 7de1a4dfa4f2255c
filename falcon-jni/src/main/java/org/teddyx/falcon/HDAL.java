package org.teddyx.falcon;

/**
 * The Novint Haptic Device Abstraction Layer (HDAL) over JNI. Names follow Novint's {@code hdl.h}
 * so that the thesis (Section IV), the HDAL reference and this class read side by side.
 */
public final class HDAL {
    static {
        NativeLibrary.load();
    }

    private HDAL() {}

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
