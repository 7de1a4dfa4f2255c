package org.teddyx.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link AtomicFile} on real files: what it replaces, what it refuses, what it keeps and what it leaves behind. */
class AtomicFileTest {
    @TempDir
    Path dir;

    private static void write(Path target, String text) throws IOException {
        AtomicFile.write(target, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    /** Runs a command; whether it ran and succeeded. */
    private static boolean run(String... command) throws InterruptedException {
        try {
            return new ProcessBuilder(command).inheritIO().start().waitFor() == 0;
        } catch (IOException e) {
            return false;
        }
    }

    private List<Path> temporaries() throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.filter(f -> f.getFileName().toString().startsWith(".teddyx-")).toList();
        }
    }

    @Test
    void aSymbolicLinkHasItsTargetReplaced_andStaysALink() throws Exception {
        Path real = Files.writeString(dir.resolve("real.obj"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.obj"), Path.of("real.obj"));
        write(link, "new");
        assertTrue(Files.isSymbolicLink(link), "the link is kept");
        assertEquals(Path.of("real.obj"), Files.readSymbolicLink(link));
        assertEquals("new", Files.readString(real));
        assertTrue(temporaries().isEmpty(), temporaries().toString());
    }

    @Test
    void aDanglingLinkCreatesItsTarget_inTheTargetsFolder() throws Exception {
        Path elsewhere = Files.createDirectory(dir.resolve("elsewhere"));
        Path link = Files.createSymbolicLink(dir.resolve("link.obj"), elsewhere.resolve("made.obj"));
        write(link, "made");
        assertTrue(Files.isSymbolicLink(link));
        assertEquals("made", Files.readString(elsewhere.resolve("made.obj")));
    }

    @Test
    void aFifoIsRefusedInOneLine_andStaysAFifo() throws Exception {
        Path fifo = dir.resolve("fifo");
        assumeTrue(run("mkfifo", fifo.toString()), "no mkfifo here");
        OutputFileException e = assertThrows(OutputFileException.class, () -> write(fifo, "x"));
        assertEquals(fifo + ": is a FIFO, not a regular file", e.getMessage());
        assertFalse(Files.isRegularFile(fifo), "still the FIFO");
        assertTrue(Files.exists(fifo, LinkOption.NOFOLLOW_LINKS));
        assertTrue(temporaries().isEmpty());
    }

    /**
     * On a device node of its own (a copy of /dev/null's, made in the test folder): were the
     * refusal broken, a write to the real /dev/null as root would replace the machine's.
     */
    @Test
    void aDeviceIsRefusedInOneLine_andStaysADevice() throws Exception {
        Path device = dir.resolve("null");
        assumeTrue(run("mknod", device.toString(), "c", "1", "3"), "cannot make a device node here (not root?)");
        OutputFileException e = assertThrows(OutputFileException.class, () -> write(device, "x"));
        assertEquals(device + ": is a device, not a regular file", e.getMessage());
        assertFalse(Files.isRegularFile(device), "still the device");
        assertTrue(Files.exists(device, LinkOption.NOFOLLOW_LINKS));
        assertTrue(temporaries().isEmpty());
    }

    @Test
    void devNullIsRefusedAsAnOutput() {
        Path devNull = Path.of("/dev/null");
        assumeTrue(Files.exists(devNull) && !Files.isRegularFile(devNull));
        OutputFileException e = assertThrows(OutputFileException.class, () -> AtomicFile.check(devNull));
        assertEquals("/dev/null: is a device, not a regular file", e.getMessage());
    }

    @Test
    void aLinkToTheStandardOutputIsRefused_ratherThanRenamedOverWhatTheShellRedirectedInto() {
        Path stdout = Path.of("/dev/stdout");
        assumeTrue(Files.isSymbolicLink(stdout));
        OutputFileException e = assertThrows(OutputFileException.class, () -> AtomicFile.check(stdout));
        assertTrue(e.getMessage().startsWith("/dev/stdout: is "), e.getMessage());
        assertTrue(e.getMessage().endsWith(", not a regular file"), e.getMessage());
    }

    @Test
    void aDirectoryIsRefusedInOneLine_andKeepsWhatIsInIt() throws Exception {
        Path folder = Files.createDirectory(dir.resolve("out.obj"));
        Files.writeString(folder.resolve("inside"), "kept");
        OutputFileException e = assertThrows(OutputFileException.class, () -> write(folder, "x"));
        assertEquals(folder + ": is a directory, not a regular file", e.getMessage());
        assertEquals("kept", Files.readString(folder.resolve("inside")));
    }

    @Test
    void aReadOnlyFileIsRefused_andKeepsItsContent() throws Exception {
        Path file = Files.writeString(dir.resolve("out.obj"), "precious");
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("r--r--r--"));
        OutputFileException e = assertThrows(OutputFileException.class, () -> write(file, "x"));
        assertEquals(file + ": the file is read-only", e.getMessage());
        assertEquals("precious", Files.readString(file));
        assertTrue(temporaries().isEmpty());
    }

    @Test
    void aMissingFolderIsNamed() {
        Path target = dir.resolve("no-such-folder").resolve("out.obj");
        OutputFileException e = assertThrows(OutputFileException.class, () -> write(target, "x"));
        assertEquals(target.getParent() + ": no such directory", e.getMessage());
        assertFalse(Files.exists(target.getParent()), "a mistyped folder is not made");
    }

    @Test
    void anExistingFileKeepsItsPermissionBits() throws Exception {
        for (String mode : List.of("rw-r-----", "rw-rw-rw-", "rwxr-xr--", "-w-------")) {
            Path file = Files.writeString(dir.resolve("out-" + mode + ".obj"), "old");
            Files.setPosixFilePermissions(file, PosixFilePermissions.fromString(mode));
            write(file, "new");
            assertEquals(mode, PosixFilePermissions.toString(Files.getPosixFilePermissions(file)));
            assertEquals("new", Files.readString(file));
        }
    }

    @Test
    void aNewFileGetsTheModeAPlainWriteGivesInTheSameFolder() throws Exception {
        Path plain = Files.writeString(dir.resolve("plain.obj"), "x");
        Path atomic = dir.resolve("atomic.obj");
        write(atomic, "x");
        assertEquals(PosixFilePermissions.toString(Files.getPosixFilePermissions(plain)),
                PosixFilePermissions.toString(Files.getPosixFilePermissions(atomic)));
    }

    @Test
    void aLongButLegalNameIsWritten_theTemporaryNameDoesNotAddToIt() throws Exception {
        Path target = dir.resolve("f".repeat(246) + ".obj");
        assertEquals(250, target.getFileName().toString().getBytes(StandardCharsets.UTF_8).length);
        write(target, "long");
        assertEquals("long", Files.readString(target));
        Path longest = dir.resolve("g".repeat(251) + ".obj"); // 255 bytes: NAME_MAX itself
        write(longest, "longest");
        assertEquals("longest", Files.readString(longest));
    }

    @Test
    void aFullDisk_namesThePathAndTheReason_keepsTheOldFile_andLeavesNoTemporary() throws Exception {
        Path file = Files.writeString(dir.resolve("out.obj"), "old");
        OutputFileException e = assertThrows(OutputFileException.class, () -> AtomicFile.write(file, out -> {
            out.write("half a fi".getBytes(StandardCharsets.UTF_8));
            throw new IOException("No space left on device");
        }));
        assertEquals(file + ": no space left on device", e.getMessage());
        assertEquals("old", Files.readString(file));
        assertTrue(temporaries().isEmpty(), temporaries().toString());
    }

    @Test
    void theSystemsReasonsAreSaidWithoutTheirPaths() {
        assertEquals("permission denied", OutputFileException.reason(new AccessDeniedException("/a/b")));
        assertEquals("no space left on device",
                OutputFileException.reason(new FileSystemException("/a/b", null, "No space left on device")));
        assertEquals("read-only file system", OutputFileException.reason(new FileSystemException("/a", null, "Read-only file system")));
        assertEquals("PNG writer missing", OutputFileException.reason(new IOException("PNG writer missing")));
        assertEquals(123, OutputFileException.reason(new IOException("x".repeat(10_000))).length(), "a long message is cut");
    }

    @Test
    void aLeftoverOfAWriterThatIsGoneIsDeletedByTheNextWrite_andALiveWritersIsKept() throws Exception {
        Process gone = new ProcessBuilder("true").start();
        assertEquals(0, gone.waitFor());
        Path leftover = Files.writeString(dir.resolve(".teddyx-" + gone.pid() + "-0123abcd.tmp"), "killed mid-write");
        long live = ProcessHandle.current().parent().orElseThrow().pid();
        Path inFlight = Files.writeString(dir.resolve(".teddyx-" + live + "-89abcdef.tmp"), "being written");
        Path notOurs = Files.writeString(dir.resolve(".teddyx-notes.tmp"), "someone else's");
        write(dir.resolve("out.obj"), "x");
        assertFalse(Files.exists(leftover), "the dead writer's temporary is gone");
        assertTrue(Files.exists(inFlight), "a running writer's temporary is left alone");
        assertTrue(Files.exists(notOurs), "a name that is not ours is left alone");
    }
}
