package org.teddyx.cli;

import java.util.ArrayList;
import java.util.List;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflationOptions;
import org.teddyx.geometry.inflation.Smoothing;

/** Parses the inflation options shared by {@code inflate} and {@code humps}; leaves the rest to the command. */
final class InflationArguments {
    InflationOptions options = InflationOptions.DEFAULT;
    final List<String> rest = new ArrayList<>();

    static InflationArguments parse(List<String> args) throws UsageException {
        InflationArguments a = new InflationArguments();
        for (int i = 0; i < args.size(); i++) {
            String arg = args.get(i);
            try {
                switch (arg) {
                    case "--elevation" -> a.options = a.options.withElevation(number(args, ++i, arg));
                    case "--elevation-mode" -> a.options = a.options.withMode(ElevationMode.of(value(args, ++i, arg)));
                    case "--roundness" -> a.options = a.options.withRoundness(integer(args, ++i, arg));
                    case "--smooth" -> a.options = a.options.withSmoothing(Smoothing.of(value(args, ++i, arg)));
                    case "--iterations" -> a.options = a.options.withIterations(integer(args, ++i, arg));
                    default -> a.rest.add(arg);
                }
            } catch (IllegalArgumentException e) {
                throw new UsageException(arg + ": " + e.getMessage());
            }
        }
        return a;
    }

    static String value(List<String> args, int i, String option) throws UsageException {
        if (i >= args.size()) {
            throw new UsageException(option + " needs a value");
        }
        return args.get(i);
    }

    private static double number(List<String> args, int i, String option) throws UsageException {
        String v = value(args, i, option);
        try {
            return Double.parseDouble(v);
        } catch (NumberFormatException e) {
            throw new UsageException(option + " needs a number, got '" + v + "'");
        }
    }

    private static int integer(List<String> args, int i, String option) throws UsageException {
        String v = value(args, i, option);
        try {
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw new UsageException(option + " needs a whole number, got '" + v + "'");
        }
    }
}
