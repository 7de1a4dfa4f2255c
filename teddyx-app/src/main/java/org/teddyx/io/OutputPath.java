package org.teddyx.io;

import java.io.IOException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.PosixFilePermission;
import java.util.Set;

/**
 * Where a write to a path the user named really goes, checked before anything is written: the
 * path with its symbolic links followed (so the link stays and its target is replaced), the
 * folder that holds it, and the permission bits of the file it replaces. Refuses, in one line,
 * what a rename would destroy or what cannot be written: a directory, a FIFO, a device, a socket,
 * a read-only file, a missing or unwritable folder.
 *
 * @param given the path as the user gave it, for messages
 * @param file the regular file to replace or create, links followed
 * @param mode the permission bits of the existing file, or {@code null} for a new file (or a
 *     file system without POSIX permissions)
 */
record OutputPath(Path given, Path file, Set<PosixFilePermission> mode) {
    /** Linux's limit on links followed in one lookup (MAXSYMLINKS). */
    private static final int MAX_LINKS = 40;
    private static final Path PROC = Path.of("/proc");
    private static final Set<PosixFilePermission> WRITE_BITS = Set.of(PosixFilePermission.OWNER_WRITE,
            PosixFilePermission.GROUP_WRITE, PosixFilePermission.OTHERS_WRITE);

    /** The folder the file is (to be) in: the temporary file goes there, so the rename is atomic. */
    Path dir() {
        return file.getParent();
    }

    /** Checks that {@code given} can be written as a regular file, and finds where it really is. */
    static OutputPath of(Path given) throws OutputFileException {
        Path absolute = given.toAbsolutePath();
        if (absolute.getFileName() == null) {
            throw new OutputFileException(given, "is a directory, not a regular file");
        }
        // The kind is asked of the path itself, links followed by the kernel: that also sees through
        // the magic links of /proc (/dev/stdout to a pipe), which cannot be resolved by name.
        BasicFileAttributes kind = attributes(given, absolute);
        if (kind != null && !kind.isRegularFile()) {
            throw new OutputFileException(given, "is " + SpecialFiles.describe(absolute, kind) + ", not a regular file");
        }
        Path file = followLinks(given, absolute);
        Path dir = file.getParent();
        Path shownDir = file.equals(absolute) && given.getParent() != null ? given.getParent() : dir;
        if (!Files.isDirectory(dir)) {
            throw new OutputFileException(shownDir, Files.exists(dir) ? "not a directory" : "no such directory");
        }
        if (!Files.isWritable(dir)) {
            throw new OutputFileException(shownDir, isReadOnlyFileSystem(dir) ? "read-only file system" : "permission denied");
        }
        Set<PosixFilePermission> mode = null;
        if (kind != null) {
            mode = permissions(given, file);
            // Root may write any file, but a file with no write bit at all was marked read-only by
            // its owner on purpose: replacing it is what the user must be told about, not do.
            if (!Files.isWritable(file) || (mode != null && mode.stream().noneMatch(WRITE_BITS::contains))) {
                throw new OutputFileException(given, "the file is read-only");
            }
        }
        return new OutputPath(given, file, mode);
    }

    /** Checks that {@code dir} is a folder files can be written in, or can be made as one. */
    static void checkFolder(Path dir) throws OutputFileException {
        Path existing = dir.toAbsolutePath();
        while (existing != null && !Files.exists(existing)) {
            existing = existing.getParent();
        }
        Path shown = existing == null || existing.equals(dir.toAbsolutePath()) ? dir : existing;
        if (existing == null || !Files.isDirectory(existing)) {
            throw new OutputFileException(shown, "not a directory");
        }
        if (!Files.isWritable(existing)) {
            throw new OutputFileException(shown, isReadOnlyFileSystem(existing) ? "read-only file system" : "permission denied");
        }
    }

    /** The attributes of the file {@code absolute} names, links followed; {@code null} when there is none yet. */
    private static BasicFileAttributes attributes(Path given, Path absolute) throws OutputFileException {
        try {
            return Files.readAttributes(absolute, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            return null;
        } catch (FileSystemException e) {
            // "Not a directory" on the way there: the folder check below says which folder.
            if ("Not a directory".equals(e.getReason())) {
                return null;
            }
            throw OutputFileException.about(given, e);
        } catch (IOException e) {
            throw OutputFileException.about(given, e);
        }
    }

    /** {@code absolute} with the links of its last name followed (a dangling link names the file to create). */
    private static Path followLinks(Path given, Path absolute) throws OutputFileException {
        Path p = absolute;
        for (int links = 0; Files.isSymbolicLink(p); links++) {
            if (links == MAX_LINKS) {
                throw new OutputFileException(given, "too many levels of symbolic links");
            }
            try {
                // /dev/stdout, /dev/fd/N: a /proc link to whatever a descriptor has open. Renaming over
                // its target would replace the file the caller's shell redirected into, not write to it.
                if (p.getParent().toRealPath().startsWith(PROC)) {
                    throw new OutputFileException(given, "is an open file descriptor, not a regular file");
                }
                p = p.getParent().resolve(Files.readSymbolicLink(p)).normalize();
            } catch (IOException e) {
                throw OutputFileException.about(given, e);
            }
        }
        return p;
    }

    private static boolean isReadOnlyFileSystem(Path dir) {
        try {
            return Files.getFileStore(dir).isReadOnly();
        } catch (IOException e) {
            return false;
        }
    }

    private static Set<PosixFilePermission> permissions(Path given, Path file) throws OutputFileException {
        try {
            return Files.getPosixFilePermissions(file);
        } catch (UnsupportedOperationException e) {
            return null;
        } catch (IOException e) {
            throw OutputFileException.about(given, e);
        }
    }
}
