package org.teddyx.cli;

/** Command-line option values read with a usage error that names the option and the value. */
final class OptionValues {
    private OptionValues() {
    }

    /** {@code value} as a positive integer, for {@code option}. */
    static int positiveInt(String option, String value) throws UsageException {
        try {
            int v = Integer.parseInt(value);
            if (v > 0) {
                return v;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new UsageException(option + " needs a positive integer, got '" + value + "'");
    }
}
