package org.teddyx.cli;

import java.math.BigDecimal;
import java.util.function.Function;
import org.teddyx.io.InputLimits;
import org.teddyx.io.Quoted;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * The values of the numeric options, as picocli converters: a number within its
 * {@link InputLimits} range, or a refusal whose message {@link Main} completes with the option's
 * name ({@code --elevation needs a number from 0.01 to 100, got '-1'}). An annotation can name a
 * class only, hence one small class per range; the usage text reads the range back from it.
 */
public final class OptionValues {
    private OptionValues() {
    }

    /** A value refused: the converter knows why, the parser which option it was for. */
    public static final class Refused extends TypeConversionException {
        private static final long serialVersionUID = 1L;
        private final transient Function<String, String> message;

        /** @param message the one-line message, given the option's name (or the argument's label) */
        public Refused(Function<String, String> message) {
            super("refused");
            this.message = message;
        }

        String forOption(String option) {
            return message.apply(option);
        }
    }

    /** A converter whose values lie in a range, which the usage text shows. */
    interface Bounded {
        InputLimits.Range range();
    }

    /** A number in a range (NaN and the infinities are outside every range). */
    public abstract static class Decimal implements ITypeConverter<Double>, Bounded {
        private final InputLimits.Range range;

        protected Decimal(InputLimits.Range range) {
            this.range = range;
        }

        @Override
        public InputLimits.Range range() {
            return range;
        }

        @Override
        public Double convert(String value) {
            return inRange(value, range, Double::valueOf, "a number");
        }
    }

    /** A whole number in a range. */
    public abstract static class Whole implements ITypeConverter<Integer>, Bounded {
        private final InputLimits.Range range;

        protected Whole(InputLimits.Range range) {
            this.range = range;
        }

        @Override
        public InputLimits.Range range() {
            return range;
        }

        @Override
        public Integer convert(String value) {
            return inRange(value, range, Integer::valueOf, "a whole number");
        }
    }

    /** A whole number from 1 up, for the benchmarks' counts. */
    public static final class Positive implements ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            try {
                int v = Integer.parseInt(value);
                if (v > 0) {
                    return v;
                }
            } catch (NumberFormatException e) {
                // refused below
            }
            throw new Refused(option -> option + " needs a positive integer, got " + Quoted.of(value));
        }
    }

    // One class per range, each named after its option.
    public static final class Elevation extends Decimal { public Elevation() { super(InputLimits.ELEVATION); } }
    public static final class Roundness extends Whole { public Roundness() { super(InputLimits.ROUNDNESS); } }
    public static final class SmoothingIterations extends Whole { public SmoothingIterations() { super(InputLimits.SMOOTHING_ITERATIONS); } }
    public static final class RefineIterations extends Whole { public RefineIterations() { super(InputLimits.REFINE_ITERATIONS); } }
    public static final class MinDistance extends Decimal { public MinDistance() { super(InputLimits.MIN_DISTANCE); } }
    public static final class ExportSize extends Decimal { public ExportSize() { super(InputLimits.EXPORT_SIZE); } }
    public static final class BrushRadius extends Decimal { public BrushRadius() { super(InputLimits.BRUSH_RADIUS); } }
    public static final class BrushHardness extends Decimal { public BrushHardness() { super(InputLimits.BRUSH_HARDNESS); } }
    public static final class SmoothingRadius extends Decimal { public SmoothingRadius() { super(InputLimits.SMOOTHING_RADIUS); } }
    public static final class BlendRadius extends Decimal { public BlendRadius() { super(InputLimits.BLEND_RADIUS); } }
    public static final class SmoothingRounds extends Whole { public SmoothingRounds() { super(InputLimits.SMOOTHING_ROUNDS); } }
    public static final class PaintSeconds extends Decimal { public PaintSeconds() { super(InputLimits.PAINT_SECONDS); } }
    public static final class FeelSeconds extends Decimal { public FeelSeconds() { super(InputLimits.FEEL_SECONDS); } }
    public static final class BenchRuns extends Whole { public BenchRuns() { super(InputLimits.BENCH_RUNS); } }
    public static final class BenchWarmUps extends Whole { public BenchWarmUps() { super(InputLimits.BENCH_WARM_UPS); } }

    private static <T extends Number> T inRange(String value, InputLimits.Range range, Function<String, T> parse, String what) {
        try {
            T v = parse.apply(value);
            if (range.contains(v.doubleValue())) {
                return v;
            }
        } catch (NumberFormatException e) {
            // refused below
        }
        throw new Refused(option -> option + " needs " + what + " " + describe(range) + ", got " + Quoted.of(value));
    }

    /** {@code from 0.01 to 100}. */
    static String describe(InputLimits.Range range) {
        return "from " + format(range.min()) + " to " + format(range.max());
    }

    private static String format(double v) {
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }
}
