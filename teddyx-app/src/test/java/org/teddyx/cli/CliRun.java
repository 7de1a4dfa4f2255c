package org.teddyx.cli;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

/** Runs a {@code ./teddyx} command in this JVM, as the tests of the commands need it. */
final class CliRun {
    private CliRun() {}

    /** {@link Main#run} on {@code args}: its exit status, then what it printed to stdout and to stderr. */
    static String[] run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int status = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new String[] {String.valueOf(status), out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8)};
    }

    /** {@code command} alone run on {@code args} as {@code ./teddyx NAME ARGS} runs it: its status, stdout and stderr. */
    static String[] run(Command command, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int status = Main.run(command, args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new String[] {String.valueOf(status), out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8)};
    }

    /** {@code command} with {@code args} parsed into it, ready to run (a refused argument throws picocli's exception). */
    static <T extends Command> T parsed(T command, String... args) {
        Main.parser(command).parseArgs(args);
        return command;
    }
}
