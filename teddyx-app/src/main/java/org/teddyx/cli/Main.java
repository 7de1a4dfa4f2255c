package org.teddyx.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.Version;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.io.InputFileException;
import org.teddyx.io.OutputFileException;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.io.MeshFormatException;

/** The {@code ./teddyx} command line: the window by default, or one of the subcommands. */
public final class Main {
    private Main() {}

    /** Every subcommand, in the order the usage lists them. */
    static List<Command> commands() {
        return List.of(new GuiCommand(), new TriangulateCommand(), new FiguresCommand(),
                new InflateCommand(new StrokeFigureSource()), new HumpsCommand(new StrokeFigureSource()),
                new FeelCommand(), new PaintCommand(), new RefineCommand(), new CutCommand(), new SmoothCommand(),
                new ExtrudeCommand(), new DevicesCommand(), new FalconCommand(), new ExampleCommand(),
                new BenchCommand());
    }

    public static void main(String[] args) {
        int status = run(args, System.out, System.err);
        System.out.flush();
        System.exit(status);
    }

    /** Runs the command line and returns the exit status; never throws. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        List<String> rest = new ArrayList<>(Arrays.asList(args));
        if (rest.isEmpty()) {
            rest.add("gui");
        }
        String word = rest.remove(0);
        switch (word) {
            case "--version", "-V", "version" -> {
                out.println("teddyx " + Version.get());
                return Command.OK;
            }
            case "--help", "-h", "help" -> {
                printUsage(out);
                return Command.OK;
            }
            default -> { }
        }
        for (Command c : commands()) {
            if (c.name().equals(word)) {
                if (rest.contains("--help") || rest.contains("-h")) {
                    out.println("usage: teddyx " + c.synopsis());
                    out.println("  " + c.summary());
                    return Command.OK;
                }
                try {
                    return c.run(rest, out, err);
                } catch (UsageException e) {
                    report(err, word, e.getMessage() + " (see teddyx " + word + " --help)");
                    return Command.BAD_INPUT;
                } catch (InputFileException | OutputFileException | MeshFormatException | InvalidStrokeException e) {
                    report(err, word, e.getMessage()); // already names the file and where
                    return Command.BAD_INPUT;
                } catch (Exception e) {
                    report(err, word, describe(e));
                    return Command.FAILURE;
                } catch (UnsatisfiedLinkError e) {
                    // The native library could not be extracted or loaded: its message says why, in one line.
                    report(err, word, describe(e));
                    return Command.FAILURE;
                }
            }
        }
        err.println("teddyx: unknown command " + Quoted.of(word) + " (see teddyx --help)");
        return Command.BAD_INPUT;
    }

    /** The one line an error gets: line breaks in what it quotes never start a second one. */
    private static void report(PrintStream err, String command, String message) {
        err.println(("teddyx " + command + ": " + message).replace('\n', ' ').replace('\r', ' '));
    }

    static void printUsage(PrintStream out) {
        out.println("TeddyX " + Version.get() + ": sketch a closed stroke, get a 3D figure, feel and sculpt it.");
        out.println();
        out.println("usage: teddyx [COMMAND] [ARGS]");
        out.println("  teddyx --version        print the version");
        out.println("  teddyx --help           print this help");
        out.println("  teddyx COMMAND --help   print that command's usage");
        for (Command c : commands()) {
            out.printf("  teddyx %-40s %s%n", c.synopsis(), c.summary());
        }
    }

    private static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }
}
