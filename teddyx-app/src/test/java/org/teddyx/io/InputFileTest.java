package org.teddyx.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.InputStream;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.NoSuchFileException;
import org.junit.jupiter.api.Test;

/** Input files: opened with one-line reasons, read as bounded UTF-8 lines, quoted briefly. */
class InputFileTest {
    /** An endless stream of one byte value that counts what is taken from it. */
    private static final class Endless extends InputStream {
        private final byte value;
        long taken;

        Endless(char value) {
            this.value = (byte) value;
        }

        @Override
        public int read() {
            taken++;
            return value;
        }

        @Override
        public int read(byte[] b, int off, int len) {
            java.util.Arrays.fill(b, off, off + len, value);
            taken += len;
            return len;
        }
    }

    @Test
    void anEndlessInputIsRefusedOneBytePastTheLimitHavingReadNoMore() {
        Endless source = new Endless('1'); // digits forever: valid text, never a line end
        InputLimits.FileLimit limit = InputLimits.STROKE_FILE;
        TextLines lines = TextLines.of(source, "endless.json", limit);
        InputFileException e = assertThrows(InputFileException.class, lines::next);
        assertEquals("endless.json: larger than 64 MiB, the most TeddyX reads for a stroke file", e.getMessage());
        assertEquals(limit.maxBytes() + 1, source.taken);
    }

    @Test
    void anEndlessLineIsRefusedAtTheLineLimitHavingReadAtMostABufferMore() {
        Endless source = new Endless('v');
        TextLines lines = TextLines.of(source, "endless.obj", InputLimits.OBJ_FILE);
        InputFileException e = assertThrows(InputFileException.class, lines::next);
        assertEquals("endless.obj: line 1 is longer than 1 MiB, the most for an OBJ mesh", e.getMessage());
        assertTrue(source.taken <= InputLimits.OBJ_FILE.maxLineBytes() + (1 << 16), "read " + source.taken);
    }

    @Test
    void invalidUtf8IsReportedAtItsByteOffsetAndLine() {
        byte[] text = "ab\r\ncd\re?f\n".getBytes(StandardCharsets.US_ASCII);
        text[8] = (byte) 0xE9; // Latin-1's "é": in UTF-8 a lead byte, and 'f' is no continuation
        TextLines lines = TextLines.of(new ByteArrayInputStream(text), "t.txt", InputLimits.STROKE_FILE);
        InputFileException e = assertThrows(InputFileException.class, () -> {
            while (lines.next() != null) {
                // read on until it fails
            }
        });
        assertEquals("t.txt: not UTF-8 text (byte 0xE9 at byte offset 8, line 3)", e.getMessage());
    }

    @Test
    void lineEndsOfEveryKindNumberTheLinesAlikeAndAByteOrderMarkIsSkipped() throws Exception {
        byte[] bom = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};
        byte[] body = "a\r\nb\rc\n\rd".getBytes(StandardCharsets.UTF_8);
        byte[] all = new byte[bom.length + body.length];
        System.arraycopy(bom, 0, all, 0, 3);
        System.arraycopy(body, 0, all, 3, body.length);
        TextLines lines = TextLines.of(new ByteArrayInputStream(all), "t.txt", InputLimits.STROKE_FILE);
        for (String want : new String[] {"a", "b", "c", "", "d"}) {
            assertEquals(want, lines.next());
        }
        assertEquals(5, lines.lineNumber());
        assertNull(lines.next());
    }

    @Test
    void failuresToOpenAreNamedWithThePathAsGiven() {
        assertEquals("a/b.json: permission denied",
                InputFile.describe("a/b.json", new AccessDeniedException("/abs/a/b.json")).getMessage());
        assertEquals("a/b.json: no such file", InputFile.describe("a/b.json", new NoSuchFileException("/abs/a/b.json")).getMessage());
    }

    @Test
    void aQuoteIsShortAndOnOneLine() {
        String q = Quoted.of("\0".repeat(50_000_000));
        assertTrue(q.length() < 300, q);
        assertTrue(q.startsWith("'\\u0000\\u0000") && q.endsWith("...' (50000000 characters)"), q);
        assertEquals("'a\\u000ab'", Quoted.of("a\nb"));
        assertEquals("'short'", Quoted.of("short"));
        assertFalse(Quoted.of("x".repeat(41)).contains("x".repeat(41)));
    }
}
