package org.teddyx.cli;

import java.io.InputStream;
import java.io.PrintStream;
import java.util.Locale;
import org.teddyx.falcon.FalconKinematics;
import org.teddyx.io.InputLimits;
import org.teddyx.io.Quoted;
import org.teddyx.io.TextLines;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx falcon kinematics [--forces]}: the Falcon's kinematics on their own, so they
 * can be checked without a device. Reads {@code e1 e2 e3} lines (encoder counts) on standard
 * input and prints {@code x y z} in metres; with {@code --forces} reads {@code e1 e2 e3 fx fy fz}
 * (newtons) and prints the three int16 motor commands the driver would send.
 */
@CommandLine.Command(name = "falcon", description = "Falcon kinematics: 'e1 e2 e3' lines to 'x y z' (m); with --forces"
        + " 'e1 e2 e3 fx fy fz' to motor commands")
final class FalconCommand implements Command {
    private final InputStream in;

    @Parameters(index = "0", paramLabel = "kinematics", description = "the one subcommand: the kinematics, lines read on standard input")
    @WhenMissing("the only falcon subcommand is 'kinematics'")
    private String subcommand;

    @Option(names = "--forces", description = "read 'e1 e2 e3 fx fy fz' (newtons) and print the three int16 motor commands")
    private boolean forces;

    FalconCommand() {
        this(System.in);
    }

    FalconCommand(InputStream in) {
        this.in = in;
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        if (!subcommand.equals("kinematics")) {
            throw new UsageException("the only falcon subcommand is 'kinematics'");
        }
        TextLines reader = TextLines.of(in, "standard input", InputLimits.INPUT_LINES);
        double[] position = new double[3];
        double[] force = new double[3];
        int[] commands = new int[3];
        String line;
        int number = 0;
        while ((line = reader.next()) != null) {
            number++;
            String text = line.strip();
            if (text.isEmpty() || text.startsWith("#")) {
                continue;
            }
            String[] f = text.split("\\s+");
            int want = forces ? 6 : 3;
            if (f.length != want) {
                throw new UsageException("line " + number + ": expected " + (forces ? "'e1 e2 e3 fx fy fz'" : "'e1 e2 e3'")
                        + " (" + want + " numbers), got " + Quoted.of(text));
            }
            int[] e = new int[3];
            for (int i = 0; i < 3; i++) {
                e[i] = encoder(f[i], number, i + 1);
            }
            if (forces) {
                for (int i = 0; i < 3; i++) {
                    force[i] = newtons(f[3 + i], number, "xyz".charAt(i));
                }
                if (!FalconKinematics.motorCommands(e[0], e[1], e[2], force, commands)) {
                    throw unreachable(number, e);
                }
                out.println(commands[0] + " " + commands[1] + " " + commands[2]);
            } else {
                if (!FalconKinematics.forward(e[0], e[1], e[2], position)) {
                    throw unreachable(number, e);
                }
                out.println(String.format(Locale.ROOT, "%.9f %.9f %.9f", position[0], position[1], position[2]));
            }
        }
        return OK;
    }

    private static int encoder(String s, int line, int which) throws UsageException {
        try {
            int v = Integer.parseInt(s);
            if (v < Short.MIN_VALUE || v > Short.MAX_VALUE) {
                throw new UsageException("line " + line + ": encoder e" + which + " = " + v + " is outside the int16 range");
            }
            return v;
        } catch (NumberFormatException ex) {
            throw new UsageException("line " + line + ": encoder e" + which + " " + Quoted.of(s) + " is not an integer");
        }
    }

    private static double newtons(String s, int line, char axis) throws UsageException {
        try {
            double v = Double.parseDouble(s);
            if (!Double.isFinite(v)) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException ex) {
            throw new UsageException("line " + line + ": force f" + axis + " " + Quoted.of(s) + " is not a finite number");
        }
    }

    private static UsageException unreachable(int line, int[] e) {
        return new UsageException("line " + line + ": encoders (" + e[0] + ", " + e[1] + ", " + e[2]
                + ") match no position of the Falcon's arms");
    }
}
