package org.teddyx.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * A command's usage, made from its annotations alone, so it says what the parser takes: the
 * synopsis ({@code inflate STROKE [--elevation F] ... -o OUT.obj}), the sentence on what it does,
 * then each option with its range (from {@link OptionValues}) and its default.
 */
final class Usage {
    private static final int WIDTH = 100;
    private static final String INDENT = "      ";

    private Usage() {}

    /** {@code triangulate STROKE [--method thesis|exact] ... -o OUT.obj}: the name, the arguments, then the options. */
    static String synopsis(CommandSpec spec) {
        List<String> words = new ArrayList<>();
        words.add(Main.commandName(spec));
        if (!spec.subcommands().isEmpty()) {
            words.add(String.join("|", spec.subcommands().keySet()) + " [OPTIONS]");
        }
        for (PositionalParamSpec p : spec.positionalParameters()) {
            if (!p.hidden()) {
                words.add(p.required() ? p.paramLabel() : "[" + p.paramLabel() + "]");
            }
        }
        for (OptionSpec o : spec.options()) {
            if (!o.hidden()) {
                String word = o.names()[0] + (o.arity().max() > 0 ? " " + o.paramLabel() : "");
                words.add(o.required() ? word : "[" + word + "]");
            }
        }
        return String.join(" ", words);
    }

    /** The sentence on what the command does (its description's first line). */
    static String summary(CommandSpec spec) {
        String[] d = spec.usageMessage().description();
        return d.length == 0 ? "" : d[0];
    }

    /** {@code ./teddyx NAME --help}. */
    static void print(CommandSpec spec, PrintStream out) {
        out.println("usage: teddyx " + synopsis(spec));
        for (String line : spec.usageMessage().description()) {
            out.println("  " + line);
        }
        if (!spec.subcommands().isEmpty()) {
            out.println();
            for (CommandLine sub : spec.subcommands().values()) {
                out.println("  teddyx " + synopsis(sub.getCommandSpec()));
                wrap(out, INDENT, summary(sub.getCommandSpec()));
            }
        }
        List<ArgSpec> described = new ArrayList<>();
        spec.positionalParameters().stream().filter(p -> !p.hidden() && p.description().length > 0).forEach(described::add);
        spec.options().stream().filter(o -> !o.hidden()).forEach(described::add);
        if (!described.isEmpty()) {
            out.println();
        }
        for (ArgSpec a : described) {
            String head = a instanceof OptionSpec o ? String.join(", ", o.names()) + (o.arity().max() > 0 ? " " + o.paramLabel() : "")
                    : a.paramLabel();
            out.println("  " + head);
            wrap(out, INDENT, String.join(" ", a.description()) + notes(a));
        }
    }

    /** The line of the command (and of each of its own subcommands) in {@code ./teddyx --help}. */
    static void list(CommandSpec spec, PrintStream out) {
        out.printf("  teddyx %-40s %s%n", synopsis(spec), summary(spec));
        for (CommandLine sub : spec.subcommands().values()) {
            list(sub.getCommandSpec(), out);
        }
    }

    /** The range the option's converter takes and the default, as the parser knows them. */
    private static String notes(ArgSpec a) {
        List<String> notes = new ArrayList<>();
        for (CommandLine.ITypeConverter<?> c : a.converters()) {
            if (c instanceof OptionValues.Bounded b) {
                notes.add(OptionValues.describe(b.range()));
            }
        }
        Object initial = a.initialValue();
        if (initial instanceof Number n && Double.isFinite(n.doubleValue()) && a.arity().max() > 0) {
            notes.add("default " + n);
        }
        return notes.isEmpty() ? "" : " (" + String.join("; ", notes) + ")";
    }

    private static void wrap(PrintStream out, String indent, String text) {
        StringBuilder line = new StringBuilder(indent);
        for (String word : text.split(" ")) {
            if (line.length() > indent.length() && line.length() + 1 + word.length() > WIDTH) {
                out.println(line);
                line.setLength(0);
                line.append(indent);
            }
            if (line.length() > indent.length()) {
                line.append(' ');
            }
            line.append(word);
        }
        if (line.length() > indent.length()) {
            out.println(line);
        }
    }
}
