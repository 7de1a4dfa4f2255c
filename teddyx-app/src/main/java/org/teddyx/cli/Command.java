package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;

/** One subcommand of {@code ./teddyx}. */
public interface Command {
    /** Exit status for success. */
    int OK = 0;
    /** Exit status for a failure that is not the user's input. */
    int FAILURE = 1;
    /** Exit status for bad usage or invalid input (an invalid stroke, a corrupt file). */
    int BAD_INPUT = 2;

    /** The word that selects it, e.g. {@code triangulate}. */
    String name();

    /** The synopsis line shown in the usage, e.g. {@code triangulate STROKE -o OUT.obj}. */
    String synopsis();

    /** One sentence on what it does. */
    String summary();

    /** Runs with the arguments after the command word; returns the exit status. */
    int run(List<String> args, PrintStream out, PrintStream err) throws Exception;
}
