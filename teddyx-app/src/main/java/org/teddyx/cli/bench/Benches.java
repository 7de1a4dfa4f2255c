package org.teddyx.cli.bench;

import java.util.List;
import org.teddyx.cli.Command;

/** Every benchmark {@code ./teddyx bench NAME} runs itself (JMH and the CDT's, which need the test classpath, are the launcher's). */
public final class Benches {
    private Benches() {}

    /** One of each, new, in the order the usage lists them: each is a picocli command named by its annotation. */
    public static List<Command> all() {
        return List.of(new FigureBench(), new HapticsBench(), new RenderBench(), new SculptBench(), new ServoBench());
    }
}
