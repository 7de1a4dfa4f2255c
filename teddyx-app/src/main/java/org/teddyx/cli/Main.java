package org.teddyx.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;
import org.teddyx.Version;
import org.teddyx.feel.DeviceKind;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.haptics.ForceModel;
import org.teddyx.io.InputFileException;
import org.teddyx.io.OutputFileException;
import org.teddyx.mesh.io.MeshFormat;
import org.teddyx.mesh.io.MeshFormatException;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;

/**
 * The {@code ./teddyx} command line: the window by default, or one of the subcommands, parsed by
 * picocli from their annotations; every refusal is one line and exit status 2.
 */
public final class Main {
    private Main() {}

    /** Every subcommand, new, in the order the usage lists them. */
    static List<Command> commands() {
        return List.of(new GuiCommand(), new TriangulateCommand(), new FiguresCommand(), new InflateCommand(), new HumpsCommand(),
                new FeelCommand(), new PaintCommand(), new RefineCommand(), new CutCommand(), new SmoothCommand(), new ExtrudeCommand(), new AddCommand(),
                new DevicesCommand(), new FalconCommand(), new ExampleCommand(), new BenchCommand());
    }

    /** What {@code ./teddyx} itself takes; the subcommands are added to it. */
    @CommandLine.Command(name = "teddyx")
    static final class Top {
        @CommandLine.Option(names = {"-V", "--version"}, versionHelp = true)
        boolean version;
        @CommandLine.Option(names = {"-h", "--help"}, usageHelp = true)
        boolean help;
    }

    public static void main(String[] args) {
        int status = run(args, System.out, System.err);
        System.out.flush();
        System.exit(status);
    }

    /** Runs the command line and returns the exit status; never throws. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        String[] words = args.length == 0 ? new String[] {"gui"} : args.clone();
        switch (words[0]) {
            case "version" -> words[0] = "--version";
            case "help" -> words[0] = "--help";
            default -> { }
        }
        if (words.length == 1 && (words[0].equals("--version") || words[0].equals("-V"))) {
            out.println("teddyx " + Version.get()); // no parser to build for it
            return Command.OK;
        }
        // Only the command asked for is read by picocli: reading all fourteen takes longer than most refusals.
        for (Command c : commands()) {
            if (c.getClass().getAnnotation(CommandLine.Command.class).name().equals(words[0])) {
                return run(parser(c), Arrays.copyOfRange(words, 1, words.length), out, err);
            }
        }
        return run(commandLine(), words, out, err);
    }

    /** The parser of {@code ./teddyx}: every command, and the benchmarks under {@code bench}. */
    static CommandLine commandLine() {
        CommandLine top = new CommandLine(new Top());
        for (Command c : commands()) {
            top.addSubcommand(withSubcommands(c));
        }
        return configured(top);
    }

    /** Runs {@code command} alone on {@code args}, as {@code ./teddyx NAME ARGS} would (for the tests of a command). */
    static int run(Command command, String[] args, PrintStream out, PrintStream err) {
        return run(parser(command), args, out, err);
    }

    /** The parser of {@code command} alone: {@code parseArgs} fills its fields. */
    static CommandLine parser(Command command) {
        return configured(withSubcommands(command));
    }

    private static CommandLine withSubcommands(Command c) {
        CommandLine line = new CommandLine(c);
        for (Command sub : c.subcommands()) {
            line.addSubcommand(withSubcommands(sub));
        }
        return line;
    }

    /** The same parsing rules everywhere; set once the subcommands are in, since picocli passes them down. */
    private static CommandLine configured(CommandLine line) {
        line.setExpandAtFiles(false);                  // a file name starting with @ is a file name
        line.setOverwrittenOptionsAllowed(true);        // an option given twice: the last one counts
        line.setSeparator(" ");                         // --size 80, as the usage shows it
        line.registerConverter(TriangulationMethod.class, TriangulationMethod::parse);
        line.registerConverter(InflationKind.class, InflationKind::of);
        line.registerConverter(ElevationMode.class, ElevationMode::of);
        line.registerConverter(Smoothing.class, Smoothing::of);
        line.registerConverter(MeshFormat.class, MeshFormat::parse);
        line.registerConverter(DeviceKind.class, DeviceKind::parse);
        line.registerConverter(ForceModel.class, ForceModel::parse);
        addHelpOption(line);
        return line;
    }

    /** {@code -h}/{@code --help} on every subcommand, left out of the synopses. */
    private static void addHelpOption(CommandLine line) {
        CommandSpec spec = line.getCommandSpec();
        if (spec.findOption("--help") == null) {
            spec.addOption(OptionSpec.builder("-h", "--help").usageHelp(true).hidden(true).description("print this usage").build());
        }
        spec.usageMessage().sortOptions(false);
        line.getSubcommands().values().forEach(Main::addHelpOption);
    }

    private static int run(CommandLine line, String[] args, PrintStream out, PrintStream err) {
        ParseResult parsed;
        try {
            parsed = line.parseArgs(args);
        } catch (ParameterException e) {
            err.println(oneLine(Refusals.of(e, args)));
            return Command.BAD_INPUT;
        }
        if (parsed.isVersionHelpRequested()) {
            out.println("teddyx " + Version.get());
            return Command.OK;
        }
        List<CommandLine> chain = parsed.asCommandLineList();
        for (CommandLine c : chain) {
            if (c.isUsageHelpRequested()) {
                if (c.getCommand() instanceof Top) {
                    printUsage(out);
                } else {
                    Usage.print(c.getCommandSpec(), out);
                }
                return Command.OK;
            }
        }
        CommandLine last = chain.get(chain.size() - 1);
        String name = commandName(last.getCommandSpec());
        if (!(last.getCommand() instanceof Command command)) {
            printUsage(out);
            return Command.OK;
        }
        try {
            return command.run(out, err);
        } catch (UsageException e) {
            err.println(oneLine("teddyx " + name + ": " + e.getMessage() + " (see teddyx " + name + " --help)"));
            return Command.BAD_INPUT;
        } catch (InputFileException | OutputFileException | MeshFormatException | InvalidStrokeException e) {
            err.println(oneLine("teddyx " + name + ": " + e.getMessage())); // already names the file and where
            return Command.BAD_INPUT;
        } catch (Exception e) {
            err.println(oneLine("teddyx " + name + ": " + describe(e)));
            return Command.FAILURE;
        } catch (UnsatisfiedLinkError e) {
            // The native library could not be extracted or loaded: its message says why, in one line.
            err.println(oneLine("teddyx " + name + ": " + describe(e)));
            return Command.FAILURE;
        }
    }

    /** {@code inflate}, {@code bench figure}: the command's words after {@code teddyx}. */
    static String commandName(CommandSpec spec) {
        String q = spec.qualifiedName(" ");
        return q.startsWith("teddyx ") ? q.substring("teddyx ".length()) : q;
    }

    /** The one line an error gets: line breaks in what it quotes never start a second one. */
    private static String oneLine(String message) {
        return message.replace('\n', ' ').replace('\r', ' ');
    }

    /** The usage of {@code ./teddyx} itself: every command with its synopsis. */
    static void printUsage(PrintStream out) {
        out.println("TeddyX " + Version.get() + ": sketch a closed stroke, get a 3D figure, feel and sculpt it.");
        out.println();
        out.println("usage: teddyx [COMMAND] [ARGS]");
        out.println("  teddyx --version        print the version");
        out.println("  teddyx --help           print this help");
        out.println("  teddyx COMMAND --help   print that command's usage");
        for (CommandLine c : commandLine().getSubcommands().values()) {
            Usage.list(c.getCommandSpec(), out);
        }
    }

    private static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }
}
