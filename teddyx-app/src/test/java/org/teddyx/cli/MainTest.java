package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/** The command line's front door: help for each command, and one line for a usage error. */
class MainTest {
    /** Every command and every command under one ({@code bench figure}). */
    private static List<CommandSpec> everyCommand() {
        List<CommandSpec> all = new ArrayList<>();
        List<CommandLine> todo = new ArrayList<>(Main.commandLine().getSubcommands().values());
        while (!todo.isEmpty()) {
            CommandLine c = todo.remove(0);
            all.add(c.getCommandSpec());
            todo.addAll(c.getSubcommands().values());
        }
        return all;
    }

    @Test
    void everyCommandsHelpPrintsItsSynopsisAndSucceeds() {
        List<CommandSpec> all = everyCommand();
        assertEquals(Main.commands().size() + 5, all.size(), "every command and the five benchmarks");
        // picocli warns on the process's own stderr (a description with a lone '%' is a format
        // string it cannot format), past the streams a command is given: listen there too.
        java.io.PrintStream stderr = System.err;
        java.io.ByteArrayOutputStream warnings = new java.io.ByteArrayOutputStream();
        System.setErr(new java.io.PrintStream(warnings, true, java.nio.charset.StandardCharsets.UTF_8));
        try {
            everyHelp(all);
        } finally {
            System.setErr(stderr);
        }
        assertEquals("", warnings.toString(java.nio.charset.StandardCharsets.UTF_8), "nothing on the process's stderr");
    }

    private static void everyHelp(List<CommandSpec> all) {
        for (CommandSpec c : all) {
            String name = Main.commandName(c);
            List<String> args = new ArrayList<>(List.of(name.split(" ")));
            args.add("--help");
            String[] r = CliRun.run(args.toArray(new String[0]));
            assertEquals("0", r[0], name + ": " + r[2]);
            assertTrue(r[1].startsWith("usage: teddyx " + Usage.synopsis(c) + System.lineSeparator()), r[1]);
            assertTrue(!Usage.summary(c).isBlank() && r[1].contains(Usage.summary(c)), r[1]);
            for (OptionSpec o : c.options()) {
                assertTrue(o.hidden() || r[1].contains("  " + String.join(", ", o.names())), name + " lists " + o.names()[0]);
            }
            assertEquals("", r[2]);
        }
    }

    @Test
    void theHelpListsEveryCommandWithItsSynopsis() {
        String[] r = CliRun.run("--help");
        assertEquals("0", r[0], r[2]);
        for (CommandSpec c : everyCommand()) {
            assertTrue(r[1].contains("  teddyx " + Usage.synopsis(c) + " "), Main.commandName(c) + "\n" + r[1]);
        }
    }

    /** The usage shows each range from the converter that refuses a value outside it, so the two cannot disagree. */
    @Test
    void everyRangeTheUsageShowsIsTheOneTheParserRefusesOutside() {
        int ranges = 0;
        for (CommandSpec c : everyCommand()) {
            String name = Main.commandName(c);
            String help = CliRun.run((name + " --help").split(" "))[1].replaceAll("\\s+", " "); // as read, not as wrapped
            for (OptionSpec o : c.options()) {
                for (CommandLine.ITypeConverter<?> converter : o.converters()) {
                    if (converter instanceof OptionValues.Bounded b) {
                        String range = OptionValues.describe(b.range());
                        assertTrue(help.contains("(" + range), name + " " + o.names()[0] + " shows " + range + ":\n" + help);
                        String above = BigDecimal.valueOf(b.range().max()).add(BigDecimal.ONE).toPlainString();
                        String[] r = CliRun.run((name + " " + o.names()[0] + " " + above).split(" "));
                        assertEquals("2", r[0], name + " " + o.names()[0] + " " + above);
                        assertEquals(1, r[2].lines().count(), r[2]);
                        assertTrue(r[2].contains(o.names()[0] + " needs a ") && r[2].contains(range + ", got '" + above + "'"), r[2]);
                        ranges++;
                    }
                }
            }
        }
        assertTrue(ranges >= 20, "options with a range: " + ranges);
    }

    /** The README's table of commands: each command it shows is one, and takes every option the row names. */
    @Test
    void everyCommandAndOptionInTheReadmeTableIsParsed() throws Exception {
        CommandLine top = Main.commandLine();
        Matcher row = Pattern.compile("(?m)^\\| `\\./teddyx ([a-z]+)(?: ([a-z]+))?([^`]*)`").matcher(Files.readString(Path.of("../README.md")));
        int rows = 0;
        while (row.find()) {
            CommandLine c = top.getSubcommands().get(row.group(1));
            if (c == null || row.group(1).equals("test")) {
                assertTrue(List.of("test").contains(row.group(1)), "README names a command there is not: " + row.group(0));
                continue;
            }
            String rest = row.group(3);
            if (row.group(2) != null && c.getSubcommands().containsKey(row.group(2))) {
                c = c.getSubcommands().get(row.group(2));
            } else if (row.group(2) != null && row.group(1).equals("bench")) {
                assertTrue(List.of("jmh", "cdt").contains(row.group(2)), "the launcher's benchmarks: " + row.group(0));
                continue;
            }
            Matcher option = Pattern.compile("(?<![\\w-])(--?[a-z][a-z-]*)").matcher(rest);
            while (option.find()) {
                assertNotNull(c.getCommandSpec().findOption(option.group(1)), row.group(0) + ": " + option.group(1));
            }
            rows++;
        }
        assertTrue(rows >= 15, "the table was read: " + rows + " rows");
    }

    @Test
    void everyCommandRefusesAWordItDoesNotTakeAndAnOptionWithoutItsValueInOneLine() {
        for (CommandSpec c : everyCommand()) {
            String name = Main.commandName(c);
            assertEquals(List.of("2", "", "teddyx " + name + ": unexpected argument '--frob' (see teddyx " + name + " --help)"),
                    lines(CliRun.run((name + " --frob").split(" "))), name);
            for (OptionSpec o : c.options()) {
                if (o.arity().min() > 0) {
                    assertEquals(List.of("2", "", "teddyx " + name + ": " + o.names()[0] + " needs a value (see teddyx " + name + " --help)"),
                            lines(CliRun.run((name + " " + o.names()[0]).split(" "))), name + " " + o.names()[0]);
                }
            }
        }
    }

    /** The status, what was printed on stdout, then each line printed on stderr. */
    private static List<String> lines(String[] run) {
        List<String> all = new ArrayList<>(List.of(run[0], run[1]));
        all.addAll(run[2].lines().toList());
        return all;
    }

    @Test
    void aUsageErrorIsOneLinePointingToTheCommandsHelp() {
        String[] r = CliRun.run("refine", "--frob");
        assertEquals("2", r[0]);
        assertEquals("teddyx refine: unexpected argument '--frob' (see teddyx refine --help)" + System.lineSeparator(), r[2]);
    }
}
