package org.teddyx.e2e;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The packaged application jar, run as a user runs it. */
class CommandLineTest {

    @Test
    void versionPrintsTheProductVersion() throws Exception {
        ChildJvm.Result r = ChildJvm.run(List.of("-jar", ChildJvm.appJar().toString(), "--version"), Map.of(), 60);
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().matches("teddyx \\d+\\.\\d+\\.\\d+\\R?"), r.out());
    }

    @Test
    void withoutADisplayTheWindowCommandExplainsAndPrintsUsageWithoutAStackTrace() throws Exception {
        Map<String, String> env = new HashMap<>();
        env.put("DISPLAY", "");
        ChildJvm.Result r = ChildJvm.run(List.of("-jar", ChildJvm.appJar().toString()), env, 60);
        assertEquals(1, r.status());
        assertTrue(r.err().contains("no display"), r.err());
        assertTrue(r.err().contains("usage: teddyx"), r.err());
        assertFalse(r.err().contains("Exception"), r.err());
        assertFalse(r.err().contains("\tat "), r.err());
    }

    @Test
    void anUnknownCommandIsABadInputOnOneLine() throws Exception {
        ChildJvm.Result r = ChildJvm.run(List.of("-jar", ChildJvm.appJar().toString(), "frobnicate"), Map.of(), 60);
        assertEquals(2, r.status());
        assertEquals("teddyx: unknown command 'frobnicate' (see teddyx --help)", r.err().strip());
    }
}
