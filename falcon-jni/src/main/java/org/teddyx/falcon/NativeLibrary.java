package org.teddyx.falcon;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Locale;
import java.util.Properties;

/**
 * Loads the falconjni native library the way LWJGL does: the library travels inside this jar
 * under {@code natives/<os>/<arch>/}, and is extracted to a versioned cache folder the first
 * time, or again whenever its checksum differs from the copy already there.
 *
 * <p>System properties:
 * <ul>
 *   <li>{@code teddyx.falcon.library} - the path of a library to load instead (for a
 *       developer's own build, or a system package);</li>
 *   <li>{@code teddyx.falcon.cache} - the cache root (default {@code $XDG_CACHE_HOME/teddyx}
 *       or {@code ~/.cache/teddyx}).</li>
 * </ul>
 * When the cache cannot be written, the library goes to {@code java.io.tmpdir/teddyx-USER} instead,
 * with one line on stderr saying so; when neither can, loading fails with one line saying why.
 */
public final class NativeLibrary {
    /** The library's base name: {@code libfalconjni.so} on Linux. */
    public static final String NAME = "falconjni";
    public static final String PATH_PROPERTY = "teddyx.falcon.library";
    public static final String CACHE_PROPERTY = "teddyx.falcon.cache";

    private static Path loaded;

    private NativeLibrary() {}

    /** Loads the library once per class loader; later calls return the same path. */
    public static synchronized Path load() {
        if (loaded != null) {
            return loaded;
        }
        String override = System.getProperty(PATH_PROPERTY);
        Path path = override != null && !override.isBlank()
                ? Paths.get(override).toAbsolutePath()
                : extract();
        try {
            System.load(path.toString());
        } catch (UnsatisfiedLinkError e) {
            throw new UnsatisfiedLinkError("cannot load " + path + ": " + e.getMessage()
                    + " (the library needs libusb-1.0 and hidapi: apt-get install libusb-1.0-0 libhidapi-libusb0)");
        }
        loaded = path;
        return path;
    }

    /** The resource name of the library for this platform, e.g. {@code natives/linux/x86_64/libfalconjni.so}. */
    static String resourceName() {
        return "natives/" + os() + "/" + arch() + "/" + System.mapLibraryName(NAME);
    }

    static String version() {
        try (InputStream in = NativeLibrary.class.getResourceAsStream("falcon-jni.properties")) {
            Properties p = new Properties();
            if (in != null) {
                p.load(in);
            }
            return p.getProperty("version", "dev");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static Path cacheRoot() {
        String configured = System.getProperty(CACHE_PROPERTY);
        if (configured != null && !configured.isBlank()) {
            return Paths.get(configured);
        }
        String xdg = System.getenv("XDG_CACHE_HOME");
        Path base = xdg != null && !xdg.isBlank()
                ? Paths.get(xdg)
                : Paths.get(System.getProperty("user.home"), ".cache");
        return base.resolve("teddyx");
    }

    private static Path extract() {
        String resource = resourceName();
        byte[] bytes;
        try (InputStream in = NativeLibrary.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) {
                throw new UnsatisfiedLinkError("no native library " + resource + " in the falcon-jni jar: "
                        + "this platform (" + os() + "/" + arch() + ") is not built; set -D" + PATH_PROPERTY + "=<path>");
            }
            bytes = in.readAllBytes();
        } catch (IOException e) {
            throw new UnsatisfiedLinkError("cannot read " + resource + " from the falcon-jni jar: " + reason(e));
        }
        Path cache = cacheRoot();
        try {
            return extractInto(cache, bytes);
        } catch (IOException e) {
            // As LWJGL does: an unwritable cache (a read-only or odd HOME) falls back to a folder of
            // this user's own in the temporary directory, and says so once.
            Path fallback = fallbackRoot();
            try {
                Files.createDirectories(fallback);
                // A shared temporary directory: a folder someone else made there could swap the library under us.
                String owner = Files.getOwner(fallback).getName();
                if (!owner.equals(System.getProperty("user.name"))) {
                    throw new IOException("owned by " + owner);
                }
                Path extracted = extractInto(fallback, bytes);
                System.err.println("teddyx: cannot write the native library cache " + cache + " (" + reason(e) + "); using "
                        + fallback + " instead");
                return extracted;
            } catch (IOException again) {
                throw new UnsatisfiedLinkError("cannot write the native library to the cache " + cache + " (" + reason(e)
                        + ") nor to " + fallback + " (" + reason(again) + "); set -D" + CACHE_PROPERTY + "=DIR to a writable folder");
            }
        }
    }

    /** {@code java.io.tmpdir/teddyx-USER}: the cache of last resort, one per user. */
    static Path fallbackRoot() {
        String user = System.getProperty("user.name", "user").replaceAll("[^A-Za-z0-9._-]", "_");
        return Paths.get(System.getProperty("java.io.tmpdir")).resolve("teddyx-" + user);
    }

    /** Extracts the library under {@code root} (versioned, per platform) unless an identical copy is there. */
    private static Path extractInto(Path root, byte[] bytes) throws IOException {
        Path dir = root.resolve("falcon-jni-" + version()).resolve(os() + "-" + arch());
        Path target = dir.resolve(System.mapLibraryName(NAME));
        if (Files.isRegularFile(target) && sha256(Files.readAllBytes(target)).equals(sha256(bytes))) {
            return target;
        }
        Files.createDirectories(dir);
        // Write beside the target, then rename: a concurrent JVM never loads a half-written file.
        Path tmp = Files.createTempFile(dir, NAME, ".tmp");
        try {
            Files.write(tmp, bytes);
            try {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
        return target;
    }

    /** The system's reason for {@code e}, without the paths a FileSystemException repeats. */
    private static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        String text = e instanceof FileSystemException f && f.getReason() != null ? f.getReason() : e.getMessage();
        return text == null ? e.getClass().getSimpleName() : text.toLowerCase(Locale.ROOT);
    }

    static String sha256(byte[] data) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(data));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is required of every Java platform", e);
        }
    }

    private static String os() {
        String name = System.getProperty("os.name").toLowerCase(Locale.ROOT);
        if (name.contains("linux")) return "linux";
        if (name.contains("mac")) return "macos";
        if (name.contains("win")) return "windows";
        return name.replaceAll("[^a-z0-9]", "");
    }

    private static String arch() {
        String arch = System.getProperty("os.arch").toLowerCase(Locale.ROOT);
        return switch (arch) {
            case "amd64", "x86_64" -> "x86_64";
            case "aarch64", "arm64" -> "aarch64";
            default -> arch;
        };
    }
}
