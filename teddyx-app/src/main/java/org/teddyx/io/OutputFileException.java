package org.teddyx.io;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/**
 * A file that cannot be written, said in one line: the path to blame and the reason, e.g.
 * {@code out.obj: no space left on device} or {@code figures: no such directory}. The reasons are
 * the system's own (its {@code strerror} text, lower-cased), never a stack trace.
 */
public final class OutputFileException extends IOException {
    private static final long serialVersionUID = 1L;
    /** How much of an unknown message is quoted: enough to recognise it, never a flood. */
    private static final int MAX_REASON = 120;

    public OutputFileException(Path path, String reason) {
        super(path + ": " + reason);
    }

    public OutputFileException(Path path, String reason, Throwable cause) {
        super(path + ": " + reason, cause);
    }

    /** {@code e} as a one-line error about {@code path} (unchanged if it already is one). */
    static OutputFileException about(Path path, IOException e) {
        if (e instanceof OutputFileException o) {
            return o;
        }
        return new OutputFileException(path, reason(e), e);
    }

    /** The system's reason for {@code e} without the paths it names: "permission denied", "no space left on device". */
    static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof NoSuchFileException) {
            return "no such file or directory";
        }
        // A FileSystemException's message repeats its paths; its reason is the strerror text alone.
        String text = e instanceof FileSystemException f && f.getReason() != null ? f.getReason() : e.getMessage();
        if (text == null || text.isBlank()) {
            return e.getClass().getSimpleName();
        }
        text = text.strip().lines().findFirst().orElse("");
        if (text.length() > MAX_REASON) {
            text = text.substring(0, MAX_REASON) + "...";
        }
        // strerror capitalises its first word ("No space left on device"); an acronym ("JPEG ...") stays.
        boolean word = text.length() > 1 && Character.isUpperCase(text.charAt(0)) && Character.isLowerCase(text.charAt(1));
        return word ? Character.toLowerCase(text.charAt(0)) + text.substring(1) : text;
    }
}
