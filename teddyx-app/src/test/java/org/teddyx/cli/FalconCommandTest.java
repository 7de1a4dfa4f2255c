package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * {@code ./teddyx falcon kinematics} against an independent Java reading of the Falcon's geometry
 * (the arm equations of FALCON.md, written again here): the printed position must give back the
 * encoders it came from, and the printed motor commands must equal trunc(-10000 tau) with tau from
 * a finite-difference Jacobian of that independent inverse kinematics.
 */
class FalconCommandTest {
    private static final double A = 0.060, B = 0.1025, C = 0.01443, D = 0.01125, E = 0.01125, F = -0.025;
    private static final double R = 0.0400, S = -0.02309;
    private static final double[] PHI = {Math.toRadians(105), Math.toRadians(-15), Math.toRadians(-135)};

    /** Motor angle of arm i for a position, from the arm equations by bisection (no closed form used). */
    private static double theta1(int i, double[] x) {
        double u = Math.cos(PHI[i]) * x[0] + Math.sin(PHI[i]) * x[1] - R;
        double v = -Math.sin(PHI[i]) * x[0] + Math.cos(PHI[i]) * x[1] - S;
        double t3 = Math.acos((v + F) / B);
        double len = D + E + B * Math.sin(t3);
        // The elbow at angle t lies at distance len from the far end: solve |far - elbow(t)| = len.
        double lo = Math.toRadians(-60), hi = Math.toRadians(90);
        for (int k = 0; k < 200; k++) {
            double mid = (lo + hi) / 2;
            double g = Math.hypot(u + C - A * Math.cos(mid), x[2] - A * Math.sin(mid)) - len;
            double glo = Math.hypot(u + C - A * Math.cos(lo), x[2] - A * Math.sin(lo)) - len;
            if (Math.signum(g) == Math.signum(glo)) lo = mid; else hi = mid;
        }
        return (lo + hi) / 2;
    }

    private static double encoder(double theta) {
        return (Math.toDegrees(theta) - 35) / 0.0364346590909;
    }

    private static String run(String input, String... args) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        FalconCommand cmd = new FalconCommand(new ByteArrayInputStream(input.getBytes(StandardCharsets.UTF_8)));
        assertEquals(Command.OK, CliRun.parsed(cmd, args).run(new PrintStream(out, true, StandardCharsets.UTF_8), System.err));
        return out.toString(StandardCharsets.UTF_8);
    }

    @Test
    void printedPositionsGiveBackTheirEncodersUnderAnIndependentInverseKinematics() throws Exception {
        Random random = new Random(5);
        StringBuilder in = new StringBuilder();
        int[][] enc = new int[200][3];
        for (int[] e : enc) {
            for (int i = 0; i < 3; i++) {
                e[i] = -900 + random.nextInt(1500);
            }
            in.append(e[0]).append(' ').append(e[1]).append(' ').append(e[2]).append('\n');
        }
        String[] lines = run(in.toString(), "kinematics").split("\\R");
        assertEquals(enc.length, lines.length);
        for (int n = 0; n < enc.length; n++) {
            String[] f = lines[n].trim().split(" ");
            double[] x = {Double.parseDouble(f[0]), Double.parseDouble(f[1]), Double.parseDouble(f[2])};
            for (int i = 0; i < 3; i++) {
                // 9 printed decimals (1 nm) move an encoder by far less than 0.001 counts.
                assertEquals(enc[n][i], encoder(theta1(i, x)), 1e-3, "line " + (n + 1) + " arm " + i);
            }
        }
    }

    @Test
    void motorCommandsAreTruncatedMinus10000TimesFiniteDifferenceJacobianTransposeTimesForce() throws Exception {
        int[] e = {-150, 80, -300};
        double[] force = {1.5, -2.0, 0.75};
        String[] p = run(e[0] + " " + e[1] + " " + e[2] + "\n", "kinematics").trim().split(" ");
        double[] x = {Double.parseDouble(p[0]), Double.parseDouble(p[1]), Double.parseDouble(p[2])};
        // J = d(theta)/d(x) by central differences; tau solves J^T tau = F.
        double h = 1e-7;
        double[][] jt = new double[3][3];
        for (int c = 0; c < 3; c++) {
            double[] xp = x.clone(), xm = x.clone();
            xp[c] += h;
            xm[c] -= h;
            for (int r = 0; r < 3; r++) {
                jt[c][r] = (theta1(r, xp) - theta1(r, xm)) / (2 * h);
            }
        }
        double[] tau = solve(jt, force);
        String out = run(e[0] + " " + e[1] + " " + e[2] + " " + force[0] + " " + force[1] + " " + force[2] + "\n",
                "kinematics", "--forces").trim();
        String[] c = out.split(" ");
        for (int i = 0; i < 3; i++) {
            assertEquals(-10000 * tau[i], Integer.parseInt(c[i]), 1.5, "motor " + i + ": " + out);
        }
    }

    @Test
    void forcesBeyondTheFalconsMaximumAreScaledToEightNewtons() throws Exception {
        String small = run("0 0 0 0.8 0.4 -0.4\n", "kinematics", "--forces").trim();
        String huge = run("0 0 0 80 40 -40\n", "kinematics", "--forces").trim();
        String[] s = small.split(" "), g = huge.split(" ");
        // 0.8/0.4/-0.4 is 0.98 N; 80/40/-40 is limited to 8 N along the same direction.
        double ratio = 8 / Math.sqrt(0.8 * 0.8 + 0.4 * 0.4 + 0.4 * 0.4);
        for (int i = 0; i < 3; i++) {
            assertEquals(Integer.parseInt(s[i]) * ratio, Integer.parseInt(g[i]), 1.5 * ratio);
        }
    }

    @Test
    void badLinesNameTheLineAndTheField() {
        UsageException a = assertThrows(UsageException.class, () -> run("0 0 0\n1 2\n", "kinematics"));
        assertTrue(a.getMessage().startsWith("line 2:"), a.getMessage());
        UsageException b = assertThrows(UsageException.class, () -> run("0 0 40000\n", "kinematics"));
        assertTrue(b.getMessage().contains("e3 = 40000") && b.getMessage().contains("int16"), b.getMessage());
        UsageException c = assertThrows(UsageException.class, () -> run("0 0 0 1 nan 0\n", "kinematics", "--forces"));
        assertTrue(c.getMessage().contains("line 1: force fy"), c.getMessage());
        UsageException d = assertThrows(UsageException.class, () -> run("32767 -32768 32767\n", "kinematics"));
        assertTrue(d.getMessage().contains("match no position"), d.getMessage());
    }

    @Test
    void binaryOrEndlessStandardInputIsRefusedNamingWhereReadingStopped() {
        String nul = assertThrows(org.teddyx.io.InputFileException.class, () -> run("0 0 0\n\0\0\0\n", "kinematics"))
                .getMessage();
        assertEquals("standard input: not UTF-8 text (a NUL byte at byte offset 6, line 2)", nul);
        String endless = assertThrows(org.teddyx.io.InputFileException.class, () -> run("1".repeat(100_000), "kinematics"))
                .getMessage();
        assertEquals("standard input: line 1 is longer than 64 KiB, the most for a line of input", endless);
    }

    private static double[] solve(double[][] m, double[] y) {
        double det = det(m);
        double[] x = new double[3];
        for (int col = 0; col < 3; col++) {
            double[][] t = new double[3][3];
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    t[r][c] = c == col ? y[r] : m[r][c];
                }
            }
            x[col] = det(t) / det;
        }
        return x;
    }

    private static double det(double[][] m) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }
}
