package org.teddyx.cli;

import java.lang.reflect.AnnotatedElement;
import java.util.List;
import java.util.function.Function;
import org.teddyx.io.Quoted;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.ParameterException;

/**
 * What picocli refuses, said in one line in the commands' own words: a word a command does not
 * take, an option without its value, what is missing ({@link WhenMissing}), a value a converter
 * refused ({@link OptionValues.Refused}, completed with the option's name) or a word its parse
 * does not know (whose message names the choices).
 */
final class Refusals {
    private Refusals() {}

    /** The one line for what picocli refused, in the words the commands have always used. */
    static String of(ParameterException e, String[] args) {
        CommandSpec spec = e.getCommandLine().getCommandSpec();
        if (e.getCommandLine().getCommand() instanceof Main.Top) {
            String word = e instanceof CommandLine.UnmatchedArgumentException u && !u.getUnmatched().isEmpty()
                    ? u.getUnmatched().get(0) : args.length > 0 ? args[0] : "";
            return "teddyx: unknown command " + Quoted.of(word) + " (see teddyx --help)";
        }
        String name = Main.commandName(spec);
        return "teddyx " + name + ": " + reason(e, spec, args) + " (see teddyx " + name + " --help)";
    }

    private static String reason(ParameterException e, CommandSpec spec, String[] args) {
        List<String> unmatched = e instanceof CommandLine.UnmatchedArgumentException u ? u.getUnmatched()
                : e.getCommandLine().getParseResult() != null ? e.getCommandLine().getParseResult().unmatched() : List.of();
        if (!unmatched.isEmpty()) { // a word it does not take says more than what is missing
            String word = unmatched.get(0);
            if (!spec.subcommands().isEmpty() && spec.positionalParameters().isEmpty() && !word.startsWith("-")) {
                return "unknown " + spec.name() + " " + Quoted.of(word) + " (" + String.join(", ", spec.subcommands().keySet()) + ")";
            }
            return "unexpected argument " + Quoted.of(word);
        }
        if (e instanceof CommandLine.MissingParameterException m && !m.getMissing().isEmpty()) {
            ArgSpec missing = m.getMissing().stream().filter(ArgSpec::isPositional).findFirst().orElse(m.getMissing().get(0));
            if (missing instanceof OptionSpec o && List.of(args).stream().anyMatch(List.of(o.names())::contains)) {
                return o.names()[0] + " needs a value"; // given, but with nothing after it
            }
            return whenMissing(missing);
        }
        Throwable cause = e.getCause();
        String option = e.getArgSpec() instanceof OptionSpec o ? o.names()[0] : e.getArgSpec() != null ? e.getArgSpec().paramLabel() : "";
        if (cause instanceof OptionValues.Refused r) {
            return r.forOption(option);
        }
        if (cause instanceof IllegalArgumentException && cause.getMessage() != null) {
            return cause.getMessage(); // the parse of a word names the choices, e.g. "unknown format \"fbx\" (obj, ply or stl)"
        }
        if (cause instanceof UsageException) {
            return cause.getMessage();
        }
        return e.getMessage();
    }

    private static String whenMissing(ArgSpec missing) {
        if (missing.userObject() instanceof AnnotatedElement element && element.isAnnotationPresent(WhenMissing.class)) {
            return element.getAnnotation(WhenMissing.class).value();
        }
        Function<ArgSpec, String> label = a -> a instanceof OptionSpec o ? o.names()[0] + " " + a.paramLabel() : a.paramLabel();
        return "name " + label.apply(missing);
    }
}
