package org.teddyx.io;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The one way TeddyX opens a file the user named for reading: a folder, a missing file and a file
 * or folder it may not read each give one line naming the path as the user gave it ("is a
 * directory", "no such file", "permission denied"), and what is read is bounded by a
 * {@link InputLimits.FileLimit} while it is read, since a device or a pipe has no size to check
 * beforehand ({@code /dev/zero} reports 0 bytes).
 */
public final class InputFile {
    /** For a file only checked, never read here. */
    private static final InputLimits.FileLimit ANY_SIZE = new InputLimits.FileLimit("a file", Long.MAX_VALUE, Integer.MAX_VALUE);

    private InputFile() {}

    /**
     * {@code file} opened for reading; reading past {@code limit}'s size throws an
     * {@link InputFileException}.
     *
     * @throws InputFileException when it cannot be opened, or is a regular file larger than the limit
     */
    public static InputStream open(Path file, InputLimits.FileLimit limit) throws InputFileException {
        if (Files.isDirectory(file)) {
            throw new InputFileException(file + ": is a directory");
        }
        InputStream in;
        try {
            in = Files.newInputStream(file);
        } catch (IOException e) {
            throw describe(file.toString(), e);
        }
        try {
            if (Files.isRegularFile(file) && Files.size(file) > limit.maxBytes()) {
                in.close();
                throw tooLarge(file.toString(), limit);
            }
        } catch (InputFileException e) {
            throw e;
        } catch (IOException e) {
            throw describe(file.toString(), e);
        }
        return bounded(in, file.toString(), limit);
    }

    /**
     * Checks that {@code file} can be opened for reading, for a file another part of the program
     * reads (the native library reads a Falcon's firmware and a replayed trajectory).
     */
    public static void requireReadable(Path file) throws InputFileException {
        try (InputStream in = open(file, ANY_SIZE)) {
            in.read(); // a folder or a device that cannot be read fails here
        } catch (InputFileException e) {
            throw e;
        } catch (IOException e) {
            throw describe(file.toString(), e);
        }
    }

    /** {@code in}, refusing to deliver more than the limit's size; errors name {@code name}. */
    public static InputStream bounded(InputStream in, String name, InputLimits.FileLimit limit) {
        return new Bounded(in, name, limit);
    }

    /** The one-line reason an I/O failure on the file called {@code name} gives the user. */
    static InputFileException describe(String name, IOException e) {
        if (e instanceof InputFileException already) {
            return already;
        }
        String reason;
        if (e instanceof NoSuchFileException || e instanceof NotDirectoryException) {
            reason = "no such file";
        } else if (e instanceof AccessDeniedException) {
            reason = "permission denied";
        } else if (e instanceof FileSystemException fs && fs.getReason() != null) {
            reason = lowerFirst(fs.getReason());
        } else if (e.getMessage() != null && !e.getMessage().isBlank()) {
            reason = "cannot be read: " + lowerFirst(e.getMessage());
        } else {
            reason = "cannot be read";
        }
        return new InputFileException(name + ": " + reason);
    }

    static InputFileException tooLarge(String name, InputLimits.FileLimit limit) {
        return new InputFileException(name + ": larger than " + limit.size() + ", the most TeddyX reads for "
                + limit.what());
    }

    private static String lowerFirst(String s) {
        String t = s.strip();
        return t.isEmpty() ? t : t.substring(0, 1).toLowerCase(Locale.ROOT) + t.substring(1);
    }

    /** Counts what it delivers and stops with an error one byte past the limit. */
    private static final class Bounded extends FilterInputStream {
        private final String name;
        private final InputLimits.FileLimit limit;
        private long count;

        Bounded(InputStream in, String name, InputLimits.FileLimit limit) {
            super(in);
            this.name = name;
            this.limit = limit;
        }

        @Override
        public int read() throws IOException {
            byte[] one = new byte[1];
            int n = read(one, 0, 1);
            return n < 0 ? -1 : one[0] & 0xff;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            long room = limit.maxBytes() - count; // asking one byte more than allowed shows the file is too large
            int ask = room >= len ? len : (int) room + 1;
            int n;
            try {
                n = super.read(b, off, ask);
            } catch (InputFileException e) {
                throw e;
            } catch (IOException e) {
                throw describe(name, e);
            }
            if (n > 0) {
                count += n;
                if (count > limit.maxBytes()) {
                    throw tooLarge(name, limit);
                }
            }
            return n;
        }

        @Override
        public long skip(long n) throws IOException {
            int read = read(new byte[(int) Math.max(0, Math.min(n, 8192))]);
            return Math.max(0, read);
        }
    }
}
