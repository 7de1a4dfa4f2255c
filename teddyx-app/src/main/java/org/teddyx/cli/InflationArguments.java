package org.teddyx.cli;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.pipeline.InflationKind;
import org.teddyx.geometry.inflation.Smoothing;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.io.InputLimits;

/**
 * Parses the options shared by {@code inflate} and {@code humps}: the triangulation the figure is
 * made from and the inflation's; leaves the rest to the command.
 */
final class InflationArguments {
    TriangulationMethod method = TriangulationMethod.EXACT;
    InflationKind kind = InflationKind.CHORDAL;
    InflationOptions options = InflationOptions.DEFAULT;
    final List<String> rest = new ArrayList<>();

    static InflationArguments parse(List<String> args) throws UsageException {
        InflationArguments a = new InflationArguments();
        for (int i = 0; i < args.size(); i++) {
            String arg = args.get(i);
            try {
                switch (arg) {
                    case "--method" -> a.method = OptionValues.word(args, ++i, arg, TriangulationMethod::parse);
                    case "--inflation" -> a.kind = OptionValues.word(args, ++i, arg, InflationKind::of);
                    case "--elevation" -> a.options = a.options.withElevation(
                            OptionValues.number(args, ++i, arg, InputLimits.ELEVATION));
                    case "--elevation-mode" -> a.options = a.options.withMode(
                            ElevationMode.of(OptionValues.value(args, ++i, arg)));
                    case "--roundness" -> a.options = a.options.withRoundness(
                            OptionValues.integer(args, ++i, arg, InputLimits.ROUNDNESS));
                    case "--smooth" -> a.options = a.options.withSmoothing(Smoothing.of(OptionValues.value(args, ++i, arg)));
                    case "--iterations" -> a.options = a.options.withIterations(
                            OptionValues.integer(args, ++i, arg, InputLimits.SMOOTHING_ITERATIONS));
                    default -> a.rest.add(arg);
                }
            } catch (IllegalArgumentException e) {
                throw new UsageException(arg + ": " + e.getMessage());
            }
        }
        return a;
    }
}
