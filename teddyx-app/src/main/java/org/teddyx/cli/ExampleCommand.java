package org.teddyx.cli;

import java.io.PrintStream;
import org.teddyx.falcon.examples.VirtualWall;
import org.teddyx.io.Quoted;
import picocli.CommandLine;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx example wall [TICKS]}: runs the first example of docs/jni.md, a virtual wall felt
 * through a servo op on the simulated Falcon ({@link VirtualWall}, in falcon-jni, so that it needs
 * nothing of the app), for TICKS servo ticks, and prints where the tool came to rest.
 */
@CommandLine.Command(name = "example", description = "the first JNI and haptics example (docs/jni.md): a virtual wall felt for TICKS"
        + " servo ticks (default 2000) on the simulated Falcon")
final class ExampleCommand implements Command {
    @Parameters(index = "0", paramLabel = "wall", description = "the example: the one there is is 'wall'")
    @WhenMissing("the one example is 'wall'")
    private String example;

    @Parameters(index = "1", paramLabel = "TICKS", arity = "0..1", description = "servo ticks to run, from 1 to 9999999 (default 2000)")
    private String ticks;

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        if (!example.equals("wall")) {
            throw new UsageException("the one example is 'wall', not " + Quoted.of(example));
        }
        if (ticks != null && !ticks.matches("[1-9][0-9]{0,6}")) {
            throw new UsageException("TICKS is a whole number from 1 to 9999999, got " + Quoted.of(ticks));
        }
        VirtualWall.main(ticks == null ? new String[0] : new String[] {ticks}); // prints on standard output
        return OK;
    }
}
