package org.teddyx.falcon.examples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HapticDevice;
import org.teddyx.falcon.ServoOp;

/**
 * The first example of docs/jni.md on the simulated Falcon, for a counted number of servo ticks:
 * the wall's force on every tick, where the tool comes to rest, and the docs showing the example's
 * Java and C sources as they are.
 */
class VirtualWallTest {
    private static final int TICKS = 2000;
    /** Where the wall's spring balances the push: HAND / STIFFNESS into the wall (m). */
    private static final double REST_DEPTH = VirtualWall.HAND / VirtualWall.STIFFNESS;

    @Test
    void theWallPushesOutFromInsideAndNotAtAllOutsideOnEveryTick() throws Exception {
        double[] x = new double[TICKS];
        double[] wallForce = new double[TICKS];
        double[] sent = new double[TICKS];
        int[] seen = {0};
        CountDownLatch allSeen = new CountDownLatch(1);
        try (HapticDevice device = HapticDevice.open("simulated")) {
            device.start();
            VirtualWall wall = new VirtualWall(device, TICKS);
            // Runs on the servo thread too, so between two of its calls the wall runs once; it takes
            // each of the wall's ticks (what it read, what it sent) once, whichever of the two runs first.
            device.createServoOp(new ServoOp() {
                private int ticksLeft = TICKS;

                @Override
                public int doIt() {
                    if (wall.ticksLeft != ticksLeft && seen[0] < TICKS) {
                        ticksLeft = wall.ticksLeft;
                        x[seen[0]] = wall.position[0];
                        wallForce[seen[0]] = wall.wallForce;
                        sent[seen[0]] = wall.force[0];
                        seen[0]++;
                    }
                    if (ticksLeft > 0) {
                        return HDAL.HDL_SERVOOP_CONTINUE;
                    }
                    allSeen.countDown();
                    return HDAL.HDL_SERVOOP_EXIT;
                }
            }, false);
            device.createServoOp(wall, false);
            assertTrue(allSeen.await(60, TimeUnit.SECONDS), "the servo loop ran the wall's " + TICKS + " ticks");
        }
        assertEquals(TICKS, seen[0]);
        int outside = 0;
        int inside = 0;
        for (int i = 0; i < TICKS; i++) {
            double depth = x[i] - VirtualWall.WALL_X;
            if (depth > 0) {
                inside++;
                assertTrue(wallForce[i] < 0, "tick " + i + ": " + depth + " m in, the wall pushes " + wallForce[i] + " N");
                assertEquals(-VirtualWall.STIFFNESS * depth, wallForce[i], 1e-12, "tick " + i);
            } else {
                outside++;
                assertEquals(0.0, wallForce[i], "tick " + i + ": outside the wall, " + -depth + " m from it");
            }
            assertEquals(wallForce[i] + VirtualWall.HAND, sent[i], 1e-12, "tick " + i + ": the wall's force and the push");
        }
        // The tool starts at the origin, a centimetre from the wall, and the push takes it in.
        assertTrue(x[0] < VirtualWall.WALL_X, "first tick at x = " + x[0]);
        assertTrue(outside > 0 && inside > 0, outside + " ticks outside, " + inside + " inside");
        assertEquals(REST_DEPTH, x[TICKS - 1] - VirtualWall.WALL_X, 0.1e-3, "where it came to rest");
    }

    @Test
    void mainPrintsThatTheToolCameToRestWhereTheWallBalancesThePush() throws Exception {
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        PrintStream original = System.out;
        System.setOut(new PrintStream(captured, true, StandardCharsets.UTF_8));
        try {
            VirtualWall.main(new String[] {Integer.toString(TICKS)});
        } finally {
            System.setOut(original);
        }
        String printed = captured.toString(StandardCharsets.UTF_8).strip();
        Matcher m = Pattern.compile("after (\\d+) ticks: (\\S+) mm into the wall, which pushes back (\\S+) N").matcher(printed);
        assertTrue(m.matches(), printed);
        assertEquals(TICKS, Integer.parseInt(m.group(1)));
        assertEquals(REST_DEPTH * 1000, Double.parseDouble(m.group(2)), 0.1, printed);
        assertEquals(VirtualWall.HAND, Double.parseDouble(m.group(3)), 0.05, printed);
    }

    @Test
    void docsJniShowsTheJavaAndTheCExampleExactlyAsTheyAre() throws IOException {
        Path root = Path.of(System.getProperty("basedir", ".")).toAbsolutePath().normalize().getParent();
        List<String> blocks = codeBlocks(Files.readString(root.resolve("docs/jni.md")));
        String java = Files.readString(root.resolve("falcon-jni/src/main/java/org/teddyx/falcon/examples/VirtualWall.java"));
        String c = Files.readString(root.resolve("native/examples/virtual_wall.c"));
        assertTrue(blocks.contains("java\n" + java), "docs/jni.md shows VirtualWall.java as it is, in a java block");
        assertTrue(blocks.contains("c\n" + c), "docs/jni.md shows native/examples/virtual_wall.c as it is, in a c block");
    }

    /** The fenced code blocks of a Markdown text, each as its language line and its lines, each line ended. */
    private static List<String> codeBlocks(String markdown) {
        List<String> blocks = new ArrayList<>();
        StringBuilder block = null;
        for (String line : markdown.split("\n", -1)) {
            if (block == null && line.startsWith("```")) {
                block = new StringBuilder(line.substring(3)).append('\n');
            } else if (block != null && line.equals("```")) {
                blocks.add(block.toString());
                block = null;
            } else if (block != null) {
                block.append(line).append('\n');
            }
        }
        return blocks;
    }
}
