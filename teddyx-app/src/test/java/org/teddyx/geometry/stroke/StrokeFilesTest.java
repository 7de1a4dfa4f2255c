package org.teddyx.geometry.stroke;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.TestPolygons;

/** Stroke files read back exactly what was written, and malformed ones say which line is wrong. */
class StrokeFilesTest {
    @TempDir
    Path tmp;

    @Test
    void jsonAndDatRoundTripEveryDoubleExactly() throws Exception {
        Stroke s = TestPolygons.star(new Random(41), 50, 0.3, 123.456);
        for (String name : new String[] {"s.json", "s.dat"}) {
            Path f = tmp.resolve(name);
            StrokeFiles.write(f, s);
            assertEquals(s, StrokeFiles.read(f), name);
        }
        try (var files = Files.list(tmp)) {
            assertEquals(2, files.count(), "no temporary files are left behind");
        }
    }

    @Test
    void jsonErrorsNameTheLine() {
        String text = "{\n  \"format\": \"teddyx-stroke\",\n  \"points\": [\n    [1, 2],\n    [3, x]\n  ]\n}\n";
        var e = assertThrows(InvalidStrokeException.class, () -> StrokeFiles.parseJson(text));
        assertTrue(e.getMessage().startsWith("line 5:"), e.getMessage());
        var missing = assertThrows(InvalidStrokeException.class, () -> StrokeFiles.parseJson("{\"format\": \"teddyx-stroke\"}"));
        assertTrue(missing.getMessage().contains("no \"points\""), missing.getMessage());
    }

    @Test
    void datLinesBecomePointLinesAndBadOnesAreNamed() {
        Stroke s = StrokeFiles.parseDat("0 0\r\n10 0\r\n5 8\r\n\r\n99 99\r\n");
        assertEquals(3, s.size());
        assertEquals(3, s.line(2));
        assertTrue(assertThrows(InvalidStrokeException.class, () -> StrokeFiles.parseDat("0 0\n1 zz\n"))
                .getMessage().startsWith("line 2:"));
        assertTrue(assertThrows(InvalidStrokeException.class, () -> StrokeFiles.parseDat("0 0\n1 1\n2 0\nHOLE\n1 0.5\n"))
                .getMessage().startsWith("line 4:"));
    }
}
