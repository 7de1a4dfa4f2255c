package org.teddyx.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;

/** Names the kind of a file that is not a regular one, as the user would: a directory, a FIFO, a device. */
final class SpecialFiles {
    /** The file-type bits of st_mode (S_IFMT) and the kinds they stand for (sys/stat.h). */
    private static final int S_IFMT = 0170000, S_IFIFO = 0010000, S_IFCHR = 0020000, S_IFBLK = 0060000, S_IFSOCK = 0140000;

    private SpecialFiles() {}

    static String describe(Path file, BasicFileAttributes kind) {
        if (kind.isDirectory()) {
            return "a directory";
        }
        int mode;
        try {
            // The "unix" view is the JDK's own on Linux and macOS; elsewhere the kind stays generic.
            mode = (Integer) Files.getAttribute(file, "unix:mode");
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException | ClassCastException e) {
            return "a special file";
        }
        return switch (mode & S_IFMT) {
            case S_IFIFO -> "a FIFO";
            case S_IFCHR, S_IFBLK -> "a device";
            case S_IFSOCK -> "a socket";
            default -> "a special file";
        };
    }
}
