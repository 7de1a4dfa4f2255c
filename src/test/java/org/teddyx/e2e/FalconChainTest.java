package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole chain against an emulated Falcon: a Java ServoOp, JNI, the native servo thread, the
 * Falcon driver, libusb's real usbdevfs code path, and a Falcon emulated on umockdev (a custom
 * ioctl handler playing the kernel's usbdevfs in front of an FTDI, boot loader, firmware and arm
 * model). The child JVM runs under the umockdev preload; the emulator reports what the device saw.
 */
class FalconChainTest {
    /** Commands after homing until the emulated user unplugs the Falcon: ten seconds at 1 kHz. */
    private static final int UNPLUG_AFTER = 10_000;

    @TempDir
    Path tmp;

    @Test
    void aJavaServoOpDrivesTheEmulatedFalconThroughFirmwareHomingForcesAndUnplug() throws Exception {
        Path emulator = Path.of(System.getProperty("teddyx.falconEmulator", ""));
        Path wrapper = Path.of("/usr/bin/umockdev-wrapper");
        assumeTrue(Files.isExecutable(emulator), "the emulator is not built (needs libumockdev-dev): " + emulator);
        assumeTrue(Files.isExecutable(wrapper), "umockdev-wrapper is missing (apt-get install umockdev)");

        Path image = tmp.resolve("falcon-firmware.bin");
        Path report = tmp.resolve("emulator.txt");
        Path jar = Path.of(System.getProperty("teddyx.falconJniJar"));
        String classPath = System.getProperty("java.class.path");
        List<String> cmd = new ArrayList<>(List.of(wrapper.toString(), emulator.toString(),
                "--image", image.toString(), "--home", "--unplug-after", String.valueOf(UNPLUG_AFTER), "--report", report.toString(), "--",
                Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xcheck:jni",
                "-Dteddyx.falcon.cache=" + tmp.resolve("cache"), "-cp", jar + ":" + classPath,
                FalconChainMain.class.getName(), image.toString()));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.environment().put("XDG_CONFIG_HOME", tmp.toString()); // no user configuration names a firmware
        pb.environment().remove("TEDDYX_FALCON_FIRMWARE");
        Path err = tmp.resolve("child.err");
        pb.redirectError(err.toFile());
        Process p = pb.start();
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "the chain did not finish");
        String stderr = Files.readString(err);
        assertEquals(0, p.exitValue(), out + "\n" + stderr);
        assertTrue(!stderr.contains("WARNING") || !stderr.contains("JNI"), "JNI warnings: " + stderr);

        Map<String, String> app = keyValues(out);
        Map<String, String> device = keyValues(Files.readString(report));
        // Firmware loaded through the boot loader, and the arms homed by the emulated user.
        assertEquals("running", device.get("stage"));
        assertEquals("true", app.get("homed"), out);
        assertEquals("7", device.get("homed"));
        // One packet per servo tick, forces among them, and what the device felt is what Java asked for.
        long calls = Long.parseLong(app.get("calls"));
        long ticks = Long.parseLong(app.get("ticks"));
        long sinceHomed = Long.parseLong(device.get("commands_since_homed"));
        // The op was called once a tick, for most of the run from homing to the unplugging (the
        // rest went by before the op was created): the calls counted within the loop's reset and
        // snapshot, and around them, bracket its ticks, within the tick part-done at each read.
        assertTrue(Long.parseLong(app.get("callsWithinTicks")) <= ticks + 1 && ticks <= Long.parseLong(app.get("callsAroundTicks")) + 1,
                out);
        // The op starts when the main thread gets round to it after homing, which took up to two
        // seconds on a loaded machine: the run lasts ten, so a thousand forced commands leave
        // eight seconds of slack.
        assertTrue(calls > 1000 && sinceHomed >= UNPLUG_AFTER, out + device);
        long forced = Long.parseLong(device.get("forced_commands"));
        assertTrue(forced > 1000 && forced <= sinceHomed, "forced commands " + forced + ", calls " + calls + ": " + device);
        assertEquals("0", device.get("bad_commands"));
        double[] asked = numbers(app.get("lastForce"));
        double[] felt = numbers(device.get("last_force"));
        for (int i = 0; i < 3; i++) {
            assertEquals(asked[i], felt[i], 0.1, "force component " + i + ": " + out + device);
        }
        assertTrue(Double.parseDouble(device.get("max_force")) <= 8.05);
        // Unplugged mid-run: reported as a device failure, zero force, and the servo loop goes on.
        assertEquals("1", device.get("unplugged"));
        assertTrue(app.get("failure").contains("unplugged"), out);
        assertEquals("0x15", app.get("error"), out);
        assertEquals("0.000000 0.000000 0.000000", app.get("writtenAfterFailure"));
        assertTrue(Long.parseLong(app.get("callsAfterFailure")) > 20, out);
        assertEquals("true", app.get("closed"));
    }

    private static Map<String, String> keyValues(String text) {
        Map<String, String> m = new HashMap<>();
        for (String line : text.split("\\R")) {
            int eq = line.indexOf('=');
            if (eq > 0) {
                m.put(line.substring(0, eq), line.substring(eq + 1));
            }
        }
        return m;
    }

    private static double[] numbers(String s) throws IOException {
        String[] f = s.trim().split("\\s+");
        return new double[] {Double.parseDouble(f[0]), Double.parseDouble(f[1]), Double.parseDouble(f[2])};
    }
}
