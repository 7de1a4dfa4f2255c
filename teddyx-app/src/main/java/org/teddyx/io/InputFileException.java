package org.teddyx.io;

import java.io.IOException;

/**
 * A file the user named cannot be taken as input: it is missing, a folder, unreadable, too large
 * or not UTF-8 text. The message is one line starting with the path as the user gave it.
 */
public final class InputFileException extends IOException {
    private static final long serialVersionUID = 1L;

    public InputFileException(String message) {
        super(message);
    }
}
