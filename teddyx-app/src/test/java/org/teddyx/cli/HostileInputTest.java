package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hostile input, generated here case by case as a hostile user would make it (wrong encodings,
 * huge lines and values, deep nesting, endless devices, folders and unreadable files, option
 * values out of range), each refused with exit status 2 and exactly one line on stderr that names
 * the file or the option and the reason, without a stack trace; and the valid oddities (a
 * byte-order mark, CR LF or CR line ends) accepted.
 */
class HostileInputTest {
    @TempDir
    static Path dir;

    /** A case: how to make its input, the command line to run, and what its one line must say. */
    private record Case(String name, Setup setup, List<String> says) {}

    private interface Setup {
        /** Writes the input and returns the command line. */
        String[] make() throws IOException;
    }

    private static final String SQUARE_JSON = "{\n  \"format\": \"teddyx-stroke\",\n  \"version\": 1,\n  \"points\": [\n"
            + "    [0, 0],\n    [100, 0],\n    [100, 100],\n    [0, 100]\n  ]\n}\n";
    private static final String TETRAHEDRON_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

    @TestFactory
    Stream<DynamicTest> eachHostileInputIsRefusedWithOneLineNamingWhatAndWhy() {
        List<Case> cases = new ArrayList<>();
        // Encodings.
        cases.add(new Case("binary stroke", () -> triangulate(write("binary.json", random(4096))),
                List.of("binary.json: not UTF-8 text (", "at byte offset")));
        byte[] latin1 = SQUARE_JSON.replace("teddyx-stroke", "teddyx-strok\u00e9").getBytes(StandardCharsets.ISO_8859_1);
        cases.add(new Case("Latin-1 stroke", () -> triangulate(write("latin1.json", latin1)),
                List.of("latin1.json: not UTF-8 text (byte 0xE9 at byte offset " + SQUARE_JSON.indexOf("e\"") + ", line 2)")));
        cases.add(new Case("UTF-16 stroke with a byte-order mark",
                () -> triangulate(write("utf16.json", SQUARE_JSON.getBytes(StandardCharsets.UTF_16))),
                List.of("utf16.json: not UTF-8 text (a UTF-16 byte-order mark at byte offset 0, line 1)")));
        cases.add(new Case("UTF-16 polygon without one",
                () -> triangulate(write("utf16le.dat", "0 0\n1 0\n0 1\n".getBytes(StandardCharsets.UTF_16LE))),
                List.of("utf16le.dat: not UTF-8 text (a NUL byte at byte offset 1, line 1")));
        cases.add(new Case("CR-only stroke with an error on line 6",
                () -> triangulate(write("cr.json", SQUARE_JSON.replace("[100, 0]", "[100, 0").replace('\n', '\r'))),
                List.of("cr.json: line 6: expected ']'")));
        cases.add(new Case("CR-only polygon with an error on line 6",
                () -> triangulate(write("cr.dat", "0 0\r1 0\r2 0\r2 2\r1 2\r1 2 3\r")), List.of("cr.dat: line 6: expected 'x y'")));
        cases.add(new Case("CR-only mesh with an error on line 6",
                () -> refine(write("cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rv 0 0 1\rf 1 3 2\rf 1 2 9\r")),
                List.of("cr.obj:6: vertex index 9 out of range")));
        cases.add(new Case("binary mesh", () -> refine(write("binary.obj", random(4096))), List.of("binary.obj: not UTF-8 text (")));
        // What is quoted back.
        cases.add(new Case("10 MB line", () -> triangulate(write("long.dat", "1 ".repeat(5_000_000) + "\n")),
                List.of("long.dat: line 1: expected 'x y', got '1 1 1 ", "...' (9999999 characters)")));
        cases.add(new Case("50 MB of NUL bytes", () -> triangulate(sparse("nul.dat", 50_000_000)),
                List.of("nul.dat: not UTF-8 text (a NUL byte at byte offset 0, line 1")));
        cases.add(new Case("a 100,000-character option value",
                () -> new String[] {"inflate", "s.json", "--elevation", "9".repeat(100_000), "-o", out()},
                List.of("--elevation needs a number from 0.01 to 100, got '999", "...' (100000 characters)")));
        cases.add(new Case("a 100,000-character command", () -> new String[] {"x".repeat(100_000)},
                List.of("teddyx: unknown command 'xxx", "(100000 characters) (see teddyx --help)")));
        // JSON nesting and escapes.
        cases.add(new Case("50,000 nested arrays",
                () -> triangulate(write("arrays.json", "{\"a\": " + "[".repeat(50_000) + "]".repeat(50_000) + "}")),
                List.of("arrays.json: line 1: arrays and objects nested deeper than 64")));
        cases.add(new Case("50,000 nested objects",
                () -> triangulate(write("objects.json", "{\n\"a\": " + "{\"b\": ".repeat(50_000) + "1" + "}".repeat(50_001))),
                List.of("objects.json: line 2: arrays and objects nested deeper than 64")));
        cases.add(new Case("a bad \\u escape",
                () -> triangulate(write("escape.json", "{\n  \"name\": \"x\",\n  \"note\": \"\\uZZZZ\",\n  \"points\": []\n}\n")),
                List.of("escape.json: line 3: bad \\u escape '\\uZZZZ'")));
        // Huge values.
        cases.add(new Case("coordinates near 1e300", () -> inflate(write("huge.json", SQUARE_JSON.replace("[100, 100]", "[1e300, 1e300]"))),
                List.of("huge.json: invalid stroke: point 2 (1.0E300, 1.0E300) at line 7", "outside -1e9..1e9")));
        cases.add(new Case("NaN in a polygon", () -> triangulate(write("nan.dat", "0 0\n1 0\nNaN 1\n")),
                List.of("nan.dat: invalid stroke: point 2 (NaN, 1.0) at line 3", "not a finite number")));
        cases.add(new Case("Infinity in a polygon", () -> triangulate(write("inf.dat", "0 0\n1 0\n1 Infinity\n")),
                List.of("inf.dat: invalid stroke: point 2", "not a finite number")));
        cases.add(new Case("a mesh vertex near 1e300", () -> refine(write("huge.obj", TETRAHEDRON_OBJ.replace("v 0 0 1", "v 0 0 1e300"))),
                List.of("huge.obj:4: vertex coordinate '1e300' is outside -1e9..1e9")));
        // Sizes a double cannot hold the shape at: too small, or too small beside the distance from the origin.
        cases.add(new Case("a stroke 1e-80 across", () -> inflate(write("speck.dat", "0 0\n1e-80 0\n1e-80 1e-80\n0 1e-80\n")),
                List.of("speck.dat: invalid stroke: it is 1.00e-80 across, less than 1e-6, the smallest accepted: scale it up")));
        cases.add(new Case("a stroke 2 across 1e8 from the origin",
                () -> inflate(write("far.dat", "1e8 1e8\n100000002 1e8\n100000002 100000002\n1e8 100000002\n")),
                List.of("far.dat: invalid stroke: it is 2.00 across but 1.00e+08 from the origin", "move it nearer the origin")));
        cases.add(new Case("a mesh 1e-100 across", () -> refine(write("speck.obj",
                "v 0 0 0\nv 1e-100 0 0\nv 0 1e-100 0\nv 0 0 1e-100\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n")),
                List.of("speck.obj: the figure is not workable: it is 1.00e-100 across, less than 1e-6")));
        cases.add(new Case("a mesh 1 across 1e8 from the origin",
                () -> refine(write("far.obj", TETRAHEDRON_OBJ.replace("v 0 ", "v 100000000 ").replace("v 1 ", "v 100000001 "))),
                List.of("far.obj: the figure is not workable: it is 1.00 across but 1.00e+08 from the origin")));
        cases.add(new Case("a cutting stroke beyond 1e9", () -> new String[] {"cut", write("cut-figure.obj", TETRAHEDRON_OBJ).toString(),
                write("cut-line.dat", "-1e12 0.2\n1e12 0.2\n").toString(), "-o", out()},
                List.of("the cutting stroke's point 1 (-1.0E12, 0.2) has a coordinate outside -1e9..1e9, the range accepted")));
        cases.add(new Case("a scribble beyond 1e9", () -> new String[] {"smooth", write("scribble-figure.obj", TETRAHEDRON_OBJ).toString(),
                write("scribble.dat", "0.2 0.2\n3e9 0.2\n").toString(), "-o", out()},
                List.of("the scribble's point 2 (3.0E9, 0.2) has a coordinate outside -1e9..1e9, the range accepted")));
        cases.add(new Case("a NaN normal", () -> refine(write("nan.obj", "vn 0 NaN 1\n" + TETRAHEDRON_OBJ)),
                List.of("nan.obj:1: normal component is not finite: 'NaN'")));
        cases.add(new Case("too many points", () -> triangulate(write("many.dat", manyPoints(1_000_001))),
                List.of("many.dat: line 1000001: more than 1000000 points, the most a stroke may have")));
        cases.add(new Case("too many points left by the filter", () -> triangulate(write("dense.dat", manyPoints(100_001))),
                List.of("dense.dat: invalid stroke: 100001 of its 100001 points remain after the filter, more than the 100000")));
        for (String[] option : new String[][] {
                {"inflate", "--elevation", "1e308", "--elevation needs a number from 0.01 to 100, got '1e308'"},
                {"inflate", "--elevation", "NaN", "--elevation needs a number from 0.01 to 100, got 'NaN'"},
                {"inflate", "--roundness", "1000000", "--roundness needs a whole number from 0 to 64, got '1000000'"},
                {"inflate", "--iterations", "99999", "--iterations needs a whole number from 0 to 1000, got '99999'"},
                {"inflate", "--refine-iterations", "1000000", "--refine-iterations needs a whole number from 0 to 1000"},
                {"humps", "--roundness", "-1", "--roundness needs a whole number from 0 to 64, got '-1'"},
                {"triangulate", "--min-distance", "1e300", "--min-distance needs a number from 0 to 1000000000, got '1e300'"},
                {"refine", "--iterations", "1000000", "--iterations needs a whole number from 0 to 1000, got '1000000'"},
                {"feel", "--seconds", "1e9", "--seconds needs a number from 0.5 to 3600, got '1e9'"}}) {
            cases.add(new Case(option[0] + " " + option[1] + " " + option[2],
                    () -> new String[] {option[0], "in.file", option[1], option[2], "-o", out()},
                    List.of("teddyx " + option[0] + ": " + option[3], "(see teddyx " + option[0] + " --help)")));
        }
        // Huge or endless files.
        cases.add(new Case("a 2 GB sparse stroke", () -> triangulate(sparse("sparse.json", 2_000_000_000L)),
                List.of("sparse.json: larger than 64 MiB, the most TeddyX reads for a stroke file")));
        cases.add(new Case("a 600 MB sparse mesh", () -> refine(sparse("sparse.obj", 600_000_000L)),
                List.of("sparse.obj: larger than 512 MiB, the most TeddyX reads for an OBJ mesh")));
        cases.add(new Case("a 2 MB mesh line", () -> refine(write("line.obj", "v" + " 1".repeat(1_000_000) + "\n")),
                List.of("line.obj: line 1 is longer than 1 MiB, the most for an OBJ mesh")));
        for (String device : new String[] {"/dev/zero", "/dev/urandom"}) {
            cases.add(new Case(device + " as a stroke", () -> {
                assumeTrue(Files.exists(Path.of(device)), "no " + device + " here");
                return triangulate(Path.of(device));
            }, List.of(device + ": not UTF-8 text (")));
        }
        cases.add(new Case("/dev/zero as a mesh", () -> {
            assumeTrue(Files.exists(Path.of("/dev/zero")), "no /dev/zero here");
            return refine(Path.of("/dev/zero"));
        }, List.of("/dev/zero: not UTF-8 text (a NUL byte at byte offset 0")));
        // Paths.
        cases.add(new Case("a folder as a stroke", () -> triangulate(folder("folder.json")), List.of("folder.json: is a directory")));
        cases.add(new Case("a folder as a mesh", () -> refine(folder("folder.obj")), List.of("folder.obj: is a directory")));
        cases.add(new Case("a folder as a figure to feel", () -> new String[] {"feel", folder("feel.obj").toString()},
                List.of("feel.obj: is a directory")));
        cases.add(new Case("a missing stroke", () -> inflate(dir.resolve("missing.json")), List.of("missing.json: no such file")));
        cases.add(new Case("a missing mesh", () -> refine(dir.resolve("missing.obj")), List.of("missing.obj: no such file")));
        cases.add(new Case("a path through a file", () -> triangulate(write("plain.json", SQUARE_JSON).resolve("x.json")),
                List.of("plain.json/x.json: not a directory")));
        cases.add(new Case("an unreadable stroke", () -> triangulate(unreadable(write("secret.json", SQUARE_JSON))),
                List.of("secret.json: permission denied")));
        cases.add(new Case("a stroke in an unreadable folder", () -> {
            Path inside = Files.createDirectories(dir.resolve("locked"));
            write("locked/in.json", SQUARE_JSON);
            unreadable(inside);
            return triangulate(inside.resolve("in.json"));
        }, List.of("locked/in.json: permission denied")));
        cases.add(new Case("a folder as the Falcon's firmware",
                () -> new String[] {"gui", "--firmware", folder("firmware").toString()},
                List.of("teddyx gui: --firmware ", "firmware: is a directory")));
        cases.add(new Case("a missing trajectory to replay",
                () -> new String[] {"gui", "--device", "simulated:replay=" + dir.resolve("track.txt")},
                List.of("teddyx gui: --device simulated:replay ", "track.txt: no such file")));
        return cases.stream().map(c -> DynamicTest.dynamicTest(c.name(), () -> refused(c)));
    }

    @TestFactory
    Stream<DynamicTest> validOdditiesAreAccepted() {
        List<Case> cases = List.of(
                new Case("a stroke with a UTF-8 byte-order mark", () -> triangulate(write("bom.json",
                        concat(new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF}, SQUARE_JSON.getBytes(StandardCharsets.UTF_8)))),
                        List.of()),
                new Case("a stroke with CR LF line ends", () -> triangulate(write("crlf.json", SQUARE_JSON.replace("\n", "\r\n"))),
                        List.of()),
                new Case("a stroke with CR line ends", () -> triangulate(write("cronly.json", SQUARE_JSON.replace('\n', '\r'))),
                        List.of()),
                new Case("a polygon with CR LF line ends", () -> triangulate(write("crlf.dat", "0 0\r\n1 0\r\n1 1\r\n0 1\r\n")),
                        List.of()),
                new Case("a mesh with a byte-order mark and CR LF line ends", () -> refine(write("bom.obj",
                        concat(new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF},
                                TETRAHEDRON_OBJ.replace("\n", "\r\n").getBytes(StandardCharsets.UTF_8)))), List.of()));
        return cases.stream().map(c -> DynamicTest.dynamicTest(c.name(), () -> {
            String[] r = CliRun.run(c.setup().make());
            assertEquals("0", r[0], r[2]);
            assertEquals("", r[2]);
        }));
    }

    private static void refused(Case c) throws IOException {
        String[] r = CliRun.run(c.setup().make());
        String err = r[2];
        assertEquals("2", r[0], err);
        assertTrue(err.endsWith(System.lineSeparator()) && err.lines().count() == 1, "not one line: " + err);
        assertTrue(err.startsWith("teddyx"), err);
        assertTrue(err.length() < 400, "echoes too much: " + err.length() + " characters");
        for (String words : c.says()) {
            assertTrue(err.contains(words), "expected '" + words + "' in: " + err);
        }
        assertFalse(err.contains("Exception") || err.contains("Error") || err.contains("\tat "), err);
        assertEquals("", r[1]);
    }

    private static String[] triangulate(Path stroke) {
        return new String[] {"triangulate", stroke.toString(), "-o", out()};
    }

    private static String[] inflate(Path stroke) {
        return new String[] {"inflate", stroke.toString(), "-o", out()};
    }

    private static String[] refine(Path mesh) {
        return new String[] {"refine", mesh.toString(), "-o", out()};
    }

    private static String out() {
        return dir.resolve("out.obj").toString();
    }

    private static Path write(String name, String text) throws IOException {
        return write(name, text.getBytes(StandardCharsets.UTF_8));
    }

    private static Path write(String name, byte[] bytes) throws IOException {
        return Files.write(dir.resolve(name), bytes);
    }

    /** A file of {@code size} NUL bytes that takes no disk space. */
    private static Path sparse(String name, long size) throws IOException {
        Path f = dir.resolve(name);
        try (RandomAccessFile file = new RandomAccessFile(f.toFile(), "rw")) {
            file.setLength(size);
        }
        return f;
    }

    private static Path folder(String name) throws IOException {
        return Files.createDirectories(dir.resolve(name));
    }

    /** {@code file} made unreadable; skipped where that has no effect (root reads everything). */
    private static Path unreadable(Path file) throws IOException {
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("---------"));
        assumeFalse(Files.isReadable(file), "this user reads files without permission (root); InputFileTest checks the message");
        return file;
    }

    private static byte[] random(int n) {
        byte[] b = new byte[n];
        new Random(18).nextBytes(b);
        return b;
    }

    private static String manyPoints(int n) {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < n; i++) {
            s.append(i).append(' ').append(i % 2).append('\n');
        }
        return s.toString();
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] c = new byte[a.length + b.length];
        System.arraycopy(a, 0, c, 0, a.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }
}
