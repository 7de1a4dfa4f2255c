package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine.ParameterException;

/** {@code ./teddyx gui --device NAME --firmware FILE} becomes the HDAL device name the driver parses. */
class GuiOptionsTest {
    @TempDir
    Path tmp;

    @Test
    void firmwareImpliesTheFalconAndTravelsAsADeviceOption() throws Exception {
        Path fw = Files.write(tmp.resolve("falcon.bin"), new byte[] {1, 2, 3});
        assertEquals("falcon:firmware=" + fw.toAbsolutePath(), deviceName("--firmware", fw.toString()));
        assertEquals("falcon:index=1,firmware=" + fw.toAbsolutePath(),
                deviceName("--device", "falcon:index=1", "--firmware", fw.toString()));
        assertEquals("spacemouse", deviceName("--device", "spacemouse"));
        assertNull(deviceName());
    }

    @Test
    void badOptionsAreUsageErrors() {
        assertTrue(assertThrows(UsageException.class, () -> deviceName("--firmware", tmp.resolve("none").toString()))
                .getMessage().equals("--firmware " + tmp.resolve("none") + ": no such file"));
        assertThrows(ParameterException.class, () -> deviceName("--device"));
        assertThrows(ParameterException.class, () -> deviceName("--frob"));
        String[] r = CliRun.run("gui", "--device");
        assertEquals("2", r[0]);
        assertEquals("teddyx gui: --device needs a value (see teddyx gui --help)" + System.lineSeparator(), r[2]);
        r = CliRun.run("gui", "--frob");
        assertEquals("2", r[0]);
        assertEquals("teddyx gui: unexpected argument '--frob' (see teddyx gui --help)" + System.lineSeparator(), r[2]);
    }

    /** The HDAL device name {@code ./teddyx gui ARGS} opens. */
    private static String deviceName(String... args) throws UsageException {
        return CliRun.parsed(new GuiCommand(), args).deviceName();
    }

    /** Choosing no device is a choice: the next start keeps it and does not look for a Falcon (which shows an error). */
    @Test
    void noDeviceChosenLastTime_staysNoDevice_andOnlyANeverMadeChoiceLooksForAFalcon() throws Exception {
        org.teddyx.feel.DevicePreference p = new org.teddyx.feel.DevicePreference(tmp.resolve("device.properties"));
        int[] looked = {0};
        java.util.function.BooleanSupplier plugged = () -> ++looked[0] > 0;
        assertEquals(org.teddyx.feel.DeviceKind.FALCON, GuiCommand.initialDevice(null, false, p, plugged), "never chosen: a Falcon if plugged in");
        assertEquals(1, looked[0]);
        p.save(null);
        assertTrue(p.choseNone());
        assertNull(GuiCommand.initialDevice(null, false, p, plugged), "none, remembered");
        assertEquals(1, looked[0], "and no Falcon looked for");
        p.save(org.teddyx.feel.DeviceKind.MOUSE);
        assertEquals(org.teddyx.feel.DeviceKind.MOUSE, GuiCommand.initialDevice(null, false, p, plugged));
        assertNull(GuiCommand.initialDevice(null, true, p, plugged), "--device none wins over the remembered mouse");
        assertEquals(org.teddyx.feel.DeviceKind.SIMULATED, GuiCommand.initialDevice(org.teddyx.feel.DeviceKind.SIMULATED, false, p, plugged));
        assertEquals(1, looked[0]);
    }
}
