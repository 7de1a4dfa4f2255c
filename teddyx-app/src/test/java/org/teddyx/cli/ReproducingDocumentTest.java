package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.teddyx.cli.CliRun.run;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.testing.SharedCorpus;

/**
 * REPRODUCING.md stays true: every file it names is written by {@code ./teddyx figures} and is a
 * real picture or table; every {@code console} block in it is what its command prints today; and
 * every measured number in its prose is one those commands print.
 */
class ReproducingDocumentTest {
    private static final Path ROOT = Path.of("..").toAbsolutePath().normalize();
    private static final Pattern FILE = Pattern.compile("`((?:ten-point-)?(?:illustration|drawing)-[\\w.-]+\\.(?:png|txt))`");
    private static final Pattern CONSOLE = Pattern.compile("```console\\n(.*?)```", Pattern.DOTALL);
    /** A measured number: with a decimal point, or a percentage. */
    private static final Pattern NUMBER = Pattern.compile("(?<![\\w.])(\\d+\\.\\d+|\\d+ ?%)");

    @TempDir
    static Path figures;
    private static String document;
    private static List<String> written;

    @BeforeAll
    static void writeTheFigures() throws IOException {
        document = Files.readString(ROOT.resolve("REPRODUCING.md"));
        String[] r = run("figures", "-o", figures.toString());
        assertEquals("0", r[0], r[2]);
        written = new ArrayList<>();
        for (String line : r[1].split("\n")) {
            written.add(Path.of(line.substring("wrote ".length()).trim()).getFileName().toString());
        }
    }

    @Test
    void everyFileTheDocumentNamesIsWrittenByFigures_andIsNotBlank() throws IOException {
        Matcher m = FILE.matcher(document);
        Set<String> named = new HashSet<>();
        while (m.find()) {
            named.add(m.group(1));
        }
        assertTrue(named.size() >= 28, "the document names every illustration and drawing: " + named.size());
        for (String name : named) {
            assertTrue(written.contains(name), name + " is not written by ./teddyx figures");
            Path file = figures.resolve(name);
            if (name.endsWith(".png")) {
                BufferedImage image = ImageIO.read(file.toFile());
                assertTrue(inkShare(image) > 0.01, name + " is blank: " + inkShare(image));
            } else {
                assertFalse(Files.readString(file).isBlank(), name + " is empty");
            }
        }
        for (int n = 1; n <= 26; n++) {
            String prefix = String.format("illustration-%02d-", n);
            assertTrue(named.stream().anyMatch(f -> f.startsWith(prefix)), "the document names no file for Illustration " + n);
        }
        assertTrue(named.stream().anyMatch(f -> f.startsWith("drawing-1-")) && named.stream().anyMatch(f -> f.startsWith("drawing-2-")));
    }

    @Test
    void everyConsoleBlockIsWhatItsCommandPrintsToday() throws IOException {
        Matcher m = CONSOLE.matcher(document);
        int checked = 0;
        while (m.find()) {
            String[] lines = m.group(1).split("\n");
            assertTrue(lines[0].startsWith("$ ./teddyx "), "a console block starts with its command: " + lines[0]);
            List<String> args = new ArrayList<>(List.of(lines[0].substring("$ ./teddyx ".length()).trim().split(" +")));
            Optional<List<String>> resolved = resolve(args);
            if (resolved.isEmpty()) {
                continue;  // a corpus file, and the corpus is not here
            }
            StringBuilder expected = new StringBuilder();
            for (int i = 1; i < lines.length; i++) {
                expected.append(lines[i]).append('\n');
            }
            String[] r = run(resolved.get().toArray(String[]::new));
            assertEquals("0", r[0], lines[0] + ": " + r[2]);
            assertEquals(expected.toString(), r[1].replace(System.lineSeparator(), "\n"), lines[0]);
            checked++;
        }
        assertTrue(checked >= 1, "at least the samples' blocks are checked");
    }

    @Test
    void theHumpsTableThatFiguresWritesIsTheHumpsCommandsOnTheSausage() throws IOException {
        String table = Files.readString(figures.resolve("illustration-20-humps.txt"));
        String[] r = run("humps", ROOT.resolve("teddyx-app/src/main/resources/org/teddyx/samples/elongated.json").toString());
        assertEquals("0", r[0], r[2]);
        assertTrue(table.endsWith(r[1].replace(System.lineSeparator(), "\n")), table + "\nversus\n" + r[1]);
    }

    @Test
    void everyMeasuredNumberInTheProseIsOneTheConsoleBlocksPrint() {
        StringBuilder outputs = new StringBuilder();
        Matcher blocks = CONSOLE.matcher(document);
        while (blocks.find()) {
            outputs.append(blocks.group(1)).append('\n');
        }
        String prose = CONSOLE.matcher(document).replaceAll("");
        Matcher m = NUMBER.matcher(prose);
        while (m.find()) {
            String number = m.group(1).replace(" ", "");
            assertTrue(outputs.toString().contains(number), "REPRODUCING.md quotes " + number + " but no command block prints it");
        }
    }

    /** The command's arguments with its files found: in the project, else in the shared corpus; empty when absent. */
    private static Optional<List<String>> resolve(List<String> args) {
        List<String> out = new ArrayList<>();
        for (String a : args) {
            if (a.endsWith(".json") || a.endsWith(".dat")) {
                Path inProject = ROOT.resolve(a);
                if (Files.isRegularFile(inProject)) {
                    out.add(inProject.toString());
                    continue;
                }
                Optional<Path> corpus = SharedCorpus.find("polygons").map(d -> d.resolve(a)).filter(Files::isRegularFile);
                if (corpus.isEmpty()) {
                    return Optional.empty();
                }
                out.add(corpus.get().toString());
            } else {
                out.add(a);
            }
        }
        return Optional.of(out);
    }

    /** The share of pixels that are not the background (the corner pixel's colour). */
    private static double inkShare(BufferedImage image) {
        int background = image.getRGB(0, 0), ink = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if (image.getRGB(x, y) != background) {
                    ink++;
                }
            }
        }
        return ink / (double) (image.getWidth() * image.getHeight());
    }
}
