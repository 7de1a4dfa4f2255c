package org.teddyx.cli;

/** Bad command-line usage: the message is printed on one line and the exit status is 2. */
public final class UsageException extends Exception {
    private static final long serialVersionUID = 1L;

    public UsageException(String message) {
        super(message);
    }
}
