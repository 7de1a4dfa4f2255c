package org.teddyx.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Duration;
import java.time.Instant;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ThreadLocalRandom;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The temporary files an atomic write goes through: named {@code .teddyx-PID-RANDOM.tmp} beside
 * the target (hidden, about 30 bytes whatever the target's name, so a long legal name stays legal),
 * deleted by a shutdown hook when SIGINT or SIGTERM ends the JVM mid-write, and, after a SIGKILL,
 * by the next write into the same folder: the PID in the name says whether its writer still runs.
 */
final class Temporaries {
    static final String PREFIX = ".teddyx-";
    static final String SUFFIX = ".tmp";
    private static final Pattern NAME = Pattern.compile(Pattern.quote(PREFIX) + "(\\d{1,19})-[0-9a-f]{8}" + Pattern.quote(SUFFIX));
    private static final long PID = ProcessHandle.current().pid();
    private static final Duration REUSE_MARGIN = Duration.ofMinutes(1);

    /** Temporaries being written now; the shutdown hook deletes what is left of them. */
    private static final Set<Path> IN_FLIGHT = ConcurrentHashMap.newKeySet();

    static {
        try {
            Runtime.getRuntime().addShutdownHook(new Thread(Temporaries::deleteInFlight, "teddyx-temporaries"));
        } catch (IllegalStateException e) {
            // First used while the JVM shuts down: nothing will be interrupted any more.
        }
    }

    private Temporaries() {}

    /**
     * A new, empty temporary file in {@code dir}, open for writing. Its mode is what a plain
     * write gives (0666 less the umask): no 0600 of {@code Files.createTempFile}.
     */
    static Open create(Path dir) throws IOException {
        while (true) {
            Path tmp = dir.resolve(String.format("%s%d-%08x%s", PREFIX, PID, ThreadLocalRandom.current().nextInt(), SUFFIX));
            IN_FLIGHT.add(tmp); // before it exists: a signal after the create finds it registered
            try {
                return new Open(tmp, FileChannel.open(tmp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE));
            } catch (java.nio.file.FileAlreadyExistsException e) {
                IN_FLIGHT.remove(tmp); // another writer's: draw again
            } catch (IOException | RuntimeException e) {
                IN_FLIGHT.remove(tmp);
                throw e;
            }
        }
    }

    /** A temporary file and the channel it is written through. */
    record Open(Path path, FileChannel channel) { }

    /** Deletes {@code tmp} if it is still there (renamed into place, it is not) and forgets it. */
    static void discard(Path tmp) throws IOException {
        try {
            Files.deleteIfExists(tmp);
        } finally {
            IN_FLIGHT.remove(tmp);
        }
    }

    /** Deletes the temporaries in {@code dir} left by writers that are gone (killed mid-write). */
    static void cleanLeftovers(Path dir) {
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir, PREFIX + "*" + SUFFIX)) {
            for (Path f : files) {
                Matcher m = NAME.matcher(f.getFileName().toString());
                if (m.matches() && isLeftover(f, Long.parseLong(m.group(1)))) {
                    Files.deleteIfExists(f);
                }
            }
        } catch (IOException | RuntimeException e) {
            // Cleaning is a courtesy: the write itself reports what is wrong with the folder.
        }
    }

    /** Whether the writer {@code pid} of {@code f} is gone: no such process, or one started after {@code f} was written. */
    private static boolean isLeftover(Path f, long pid) throws IOException {
        if (pid == PID) {
            return false; // ours: in flight in another thread, or gone already
        }
        Optional<ProcessHandle> writer = ProcessHandle.of(pid);
        if (writer.isEmpty()) {
            return true;
        }
        // A reused PID: the process now holding it started after the file was last written. The
        // margin covers a start time computed from a boot time in whole seconds and clock steps.
        Optional<Instant> started = writer.get().info().startInstant();
        return started.isPresent() && started.get().isAfter(Files.getLastModifiedTime(f).toInstant().plus(REUSE_MARGIN));
    }

    private static void deleteInFlight() {
        for (Path tmp : IN_FLIGHT) {
            try {
                Files.deleteIfExists(tmp);
            } catch (IOException e) {
                // Exiting: nothing more to do about it.
            }
        }
    }
}
