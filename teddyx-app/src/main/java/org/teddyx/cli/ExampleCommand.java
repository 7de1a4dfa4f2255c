package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;
import org.teddyx.falcon.examples.VirtualWall;
import org.teddyx.io.Quoted;

/**
 * {@code ./teddyx example wall [TICKS]}: runs the first example of docs/jni.md, a virtual wall felt
 * through a servo op on the simulated Falcon ({@link VirtualWall}, in falcon-jni, so that it needs
 * nothing of the app), for TICKS servo ticks, and prints where the tool came to rest.
 */
final class ExampleCommand implements Command {
    @Override
    public String name() {
        return "example";
    }

    @Override
    public String synopsis() {
        return "example wall [TICKS]";
    }

    @Override
    public String summary() {
        return "the first JNI and haptics example (docs/jni.md): a virtual wall felt for TICKS servo ticks (default 2000) on the simulated Falcon";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        if (args.isEmpty() || !args.get(0).equals("wall")) {
            throw new UsageException("the one example is 'wall'" + (args.isEmpty() ? "" : ", not " + Quoted.of(args.get(0))));
        }
        if (args.size() > 2) {
            throw new UsageException("unexpected argument " + Quoted.of(args.get(2)));
        }
        if (args.size() == 2 && !args.get(1).matches("[1-9][0-9]{0,6}")) {
            throw new UsageException("TICKS is a whole number from 1 to 9999999, got " + Quoted.of(args.get(1)));
        }
        VirtualWall.main(args.subList(1, args.size()).toArray(new String[0])); // prints on standard output
        return OK;
    }
}
