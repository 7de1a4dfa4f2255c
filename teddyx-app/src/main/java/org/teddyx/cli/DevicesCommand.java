package org.teddyx.cli;

import java.io.PrintStream;
import java.util.List;
import org.teddyx.falcon.Devices;
import picocli.CommandLine;

/** {@code ./teddyx devices}: every haptic or pointing device TeddyX can open, with its state. */
@CommandLine.Command(name = "devices", description = "list the devices found (simulated, Novint Falcons, 3D mice) and their state")
final class DevicesCommand implements Command {
    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        List<Devices.Entry> all = Devices.all();
        int width = all.stream().mapToInt(e -> e.name().length()).max().orElse(0);
        int model = all.stream().mapToInt(e -> e.model().length()).max().orElse(0);
        for (Devices.Entry e : all) {
            out.printf("%-" + width + "s  %-" + model + "s  %s%n", e.name(), e.model(), e.state());
        }
        return OK;
    }
}
