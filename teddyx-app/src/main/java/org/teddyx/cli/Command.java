package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;

/**
 * One subcommand of {@code ./teddyx}: a class annotated {@code @CommandLine.Command} (its name
 * and the sentence on what it does) whose annotated fields are its options and arguments, which
 * {@link Main} fills before it calls {@link #run}.
 */
public interface Command {
    /** Exit status for success. */
    int OK = 0;
    /** Exit status for a failure that is not the user's input. */
    int FAILURE = 1;
    /** Exit status for bad usage or invalid input (an invalid stroke, a corrupt file). */
    int BAD_INPUT = 2;

    /** Runs with the options and arguments parsed into this object; returns the exit status. */
    int run(PrintStream out, PrintStream err) throws Exception;

    /** Its own subcommands (the benchmarks of {@code bench}), each a {@code Command} too. */
    default List<Command> subcommands() {
        return List.of();
    }
}
