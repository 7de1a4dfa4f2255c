package org.teddyx.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.teddyx.Version;
import org.teddyx.io.OutputFileException;

/** The {@code ./teddyx} command line: the window by default, or one of the subcommands. */
public final class Main {
    private Main() {}

    /** Every subcommand, in the order the usage lists them. */
    static List<Command> commands() {
        return List.of(new GuiCommand(), new TriangulateCommand(), new FiguresCommand(),
                new InflateCommand(new StrokeFigureSource()), new HumpsCommand(new StrokeFigureSource()),
                new FeelCommand(), new RefineCommand(), new DevicesCommand(), new FalconCommand(), new BenchCommand());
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
                try {
                    return c.run(rest, out, err);
                } catch (UsageException e) {
                    err.println("teddyx " + word + ": " + e.getMessage());
                    err.println("usage: teddyx " + c.synopsis());
                    return Command.BAD_INPUT;
                } catch (OutputFileException e) {
                    err.println("teddyx " + word + ": " + e.getMessage());
                    return Command.BAD_INPUT;
                } catch (Exception e) {
                    err.println("teddyx " + word + ": " + describe(e));
                    return Command.FAILURE;
                } catch (UnsatisfiedLinkError e) {
                    // The native library could not be extracted or loaded: its message says why, in one line.
                    err.println("teddyx " + word + ": " + describe(e));
                    return Command.FAILURE;
                }
            }
        }
        err.println("teddyx: unknown command '" + word + "'");
        printUsage(err);
        return Command.BAD_INPUT;
    }

    static void printUsage(PrintStream out) {
        out.println("TeddyX " + Version.get() + ": sketch a closed stroke, get a 3D figure, feel and sculpt it.");
        out.println();
        out.println("usage: teddyx [COMMAND] [ARGS]");
        out.println("  teddyx --version        print the version");
        out.println("  teddyx --help           print this help");
        for (Command c : commands()) {
            out.printf("  teddyx %-40s %s%n", c.synopsis(), c.summary());
        }
    }

    private static String describe(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }
}
