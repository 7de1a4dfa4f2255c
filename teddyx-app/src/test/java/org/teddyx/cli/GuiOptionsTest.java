package org.teddyx.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./teddyx gui --device NAME --firmware FILE} becomes the HDAL device name the driver parses. */
class GuiOptionsTest {
    @TempDir
    Path tmp;

    @Test
    void firmwareImpliesTheFalconAndTravelsAsADeviceOption() throws Exception {
        Path fw = Files.write(tmp.resolve("falcon.bin"), new byte[] {1, 2, 3});
        assertEquals("falcon:firmware=" + fw.toAbsolutePath(), GuiCommand.deviceName(List.of("--firmware", fw.toString())));
        assertEquals("falcon:index=1,firmware=" + fw.toAbsolutePath(),
                GuiCommand.deviceName(List.of("--device", "falcon:index=1", "--firmware", fw.toString())));
        assertEquals("spacemouse", GuiCommand.deviceName(List.of("--device", "spacemouse")));
        assertNull(GuiCommand.deviceName(List.of()));
    }

    @Test
    void badOptionsAreUsageErrors() {
        assertTrue(assertThrows(UsageException.class, () -> GuiCommand.deviceName(List.of("--firmware", tmp.resolve("none").toString())))
                .getMessage().equals("--firmware " + tmp.resolve("none") + ": no such file"));
        assertThrows(UsageException.class, () -> GuiCommand.deviceName(List.of("--device")));
        assertThrows(UsageException.class, () -> GuiCommand.deviceName(List.of("--frob")));
    }
}
