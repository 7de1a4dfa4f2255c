package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;
import org.teddyx.falcon.Devices;
import org.teddyx.io.Quoted;

/** {@code ./teddyx devices}: every haptic or pointing device TeddyX can open, with its state. */
final class DevicesCommand implements Command {
    @Override
    public String name() {
        return "devices";
    }

    @Override
    public String synopsis() {
        return "devices";
    }

    @Override
    public String summary() {
        return "list the devices found (simulated, Novint Falcons, 3D mice) and their state";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        if (!args.isEmpty()) {
            throw new UsageException("devices takes no arguments, got " + Quoted.of(String.join(" ", args)));
        }
        List<Devices.Entry> all = Devices.all();
        int width = all.stream().mapToInt(e -> e.name().length()).max().orElse(0);
        int model = all.stream().mapToInt(e -> e.model().length()).max().orElse(0);
        for (Devices.Entry e : all) {
            out.printf("%-" + width + "s  %-" + model + "s  %s%n", e.name(), e.model(), e.state());
        }
        return OK;
    }
}
