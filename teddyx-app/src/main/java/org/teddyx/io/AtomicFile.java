package org.teddyx.io;

import java.io.BufferedOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Writes a user's file through a temporary file beside it and a rename, so a failure or an
 * interruption never leaves half a file and never damages what was there. A symbolic link is
 * followed (its target is replaced, the link kept); a directory, FIFO, device or read-only file
 * is refused; the file keeps its permission bits, a new one gets the umask's. Every error is an
 * {@link OutputFileException}: one line naming the path and the reason.
 */
public final class AtomicFile {
    /** What goes into the file. */
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    private AtomicFile() {}

    /**
     * Checks now what {@link #write} would refuse (the folder, the kind of file, a read-only
     * file), so that a command doing long work fails at once rather than losing that work.
     */
    public static void check(Path target) throws OutputFileException {
        OutputPath.of(target);
    }

    /** Checks that files can be written in {@code dir}, which exists as a folder or can be made as one. */
    public static void checkFolder(Path dir) throws OutputFileException {
        OutputPath.checkFolder(dir);
    }

    /** Writes {@code target} from {@code content}: all of it, or (on failure) none of it. */
    public static void write(Path target, Content content) throws IOException {
        OutputPath where = OutputPath.of(target);
        Temporaries.cleanLeftovers(where.dir());
        Temporaries.Open tmp;
        try {
            tmp = Temporaries.create(where.dir());
        } catch (IOException e) {
            throw OutputFileException.about(where.dir(), e);
        }
        try {
            try (var channel = tmp.channel()) {
                OutputStream out = new BufferedOutputStream(Channels.newOutputStream(channel), 1 << 16);
                content.writeTo(new Unclosable(out));
                out.flush();
                channel.force(false); // on disk before the rename: a crash leaves the old file or the new, whole
            }
            if (where.mode() != null) {
                Files.setPosixFilePermissions(tmp.path(), where.mode());
            }
            try {
                Files.move(tmp.path(), where.file(), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp.path(), where.file(), StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException e) {
            throw OutputFileException.about(target, e);
        } finally {
            Temporaries.discard(tmp.path());
        }
    }

    /** The stream a {@link Content} writes to: closing it is left to the write, which still has to sync. */
    private static final class Unclosable extends FilterOutputStream {
        Unclosable(OutputStream out) {
            super(out);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            out.write(b, off, len);
        }

        @Override
        public void close() throws IOException {
            out.flush();
        }
    }
}
