package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;
import org.teddyx.cli.bench.Benches;
import picocli.CommandLine;

/**
 * {@code ./teddyx bench NAME [OPTIONS]}: the project's own benchmarks, for figures JMH is not the
 * right tool for (latency distributions of a 1 kHz loop, end-to-end pipeline timings), each a
 * subcommand ({@link Benches}). Each prints its figures beside a peer measured in the same run.
 * {@code ./teddyx bench jmh} and {@code ./teddyx bench cdt} (handled by the launcher, on the test
 * class path) run the JMH suite and the CDT's benchmark instead.
 */
@CommandLine.Command(name = "bench", description = "benchmarks: one of these, or the launcher's bench jmh [JMH ARGS] (the JMH suite)"
        + " and bench cdt (the exact CDT beside JTS and Triangle)")
final class BenchCommand implements Command {
    @Override
    public List<Command> subcommands() {
        return Benches.all();
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws UsageException {
        throw new UsageException("name a benchmark: jmh, cdt, " + String.join(", ", names()));
    }

    private static List<String> names() {
        return Benches.all().stream().map(b -> b.getClass().getAnnotation(CommandLine.Command.class).name()).sorted().toList();
    }
}
