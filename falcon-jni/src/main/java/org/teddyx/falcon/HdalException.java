package org.teddyx.falcon;

/** An HDAL error: its {@code hdlErrors.h} code, by name, and what went wrong. */
public final class HdalException extends Exception {
    private static final long serialVersionUID = 1L;

    private final int code;

    public HdalException(int code, String detail) {
        super(name(code) + (detail == null || detail.isBlank() ? "" : ": " + detail));
        this.code = code;
    }

    /** The {@code hdlErrors.h} code, e.g. {@link HDAL#HDL_INIT_DEVICE_NOT_CONNECTED}. */
    public int code() {
        return code;
    }

    /** The {@code hdlErrors.h} name of a code. */
    public static String name(int code) {
        return switch (code) {
            case HDAL.HDL_NO_ERROR -> "HDL_NO_ERROR";
            case HDAL.HDL_ERROR_STACK_OVERFLOW -> "HDL_ERROR_STACK_OVERFLOW";
            case HDAL.HDL_ERROR_INTERNAL -> "HDL_ERROR_INTERNAL";
            case HDAL.HDL_ERROR_INIT_FAILED -> "HDL_ERROR_INIT_FAILED";
            case HDAL.HDL_INIT_INI_NOT_FOUND -> "HDL_INIT_INI_NOT_FOUND";
            case HDAL.HDL_INIT_DEVICE_FAILURE -> "HDL_INIT_DEVICE_FAILURE";
            case HDAL.HDL_INIT_DEVICE_ALREADY_INITED -> "HDL_INIT_DEVICE_ALREADY_INITED";
            case HDAL.HDL_INIT_DEVICE_NOT_CONNECTED -> "HDL_INIT_DEVICE_NOT_CONNECTED";
            case HDAL.HDL_SERVO_START_ERROR -> "HDL_SERVO_START_ERROR";
            default -> String.format("HDAL error 0x%02x", code);
        };
    }

    /**
     * The most recent HDAL error, popped, for a call that has just said it failed; a servo op's
     * exception becomes the cause. Call it only after a failure: the error stack also holds
     * errors of other threads' calls.
     */
    static HdalException pop(String call) {
        String detail = HdalExtensions.lastErrorDetail();
        int code = HDAL.hdlGetError();
        if (code == HDAL.HDL_NO_ERROR) {
            return new HdalException(HDAL.HDL_ERROR_INTERNAL, call + " failed and left no error");
        }
        HdalException e = new HdalException(code, detail);
        if (detail.contains(" threw ")) {
            Throwable cause = HdalExtensions.takeServoOpException();
            if (cause != null) {
                e.initCause(cause);
            }
        }
        return e;
    }
}
