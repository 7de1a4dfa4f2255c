package org.teddyx.io;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * The lines of a UTF-8 text file, read as a stream: a line ends at LF, CR LF or a lone CR (so a
 * file from any platform numbers its lines the same), a leading byte-order mark is skipped, and
 * anything that is not UTF-8 text (an invalid byte sequence, a NUL byte) is an
 * {@link InputFileException} naming the file, the byte offset and the line. The file and each
 * line are bounded by an {@link InputLimits.FileLimit} as they are read, so no input is ever
 * read whole before it is judged.
 */
public final class TextLines implements Closeable {
    private final InputStream in;
    private final String name;
    private final InputLimits.FileLimit limit;
    private final CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
            .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
    private final byte[] buffer = new byte[1 << 16];
    private int position;
    private int end;
    private long offset; // of buffer[position] in the file
    private boolean started;
    private boolean afterCr;
    private int lineNumber;
    private byte[] line = new byte[256];

    private TextLines(InputStream in, String name, InputLimits.FileLimit limit) {
        this.in = InputFile.bounded(in, name, limit);
        this.name = name;
        this.limit = limit;
    }

    /** The lines of {@code file}, opened with {@link InputFile#open}. */
    public static TextLines open(Path file, InputLimits.FileLimit limit) throws InputFileException {
        return new TextLines(InputFile.open(file, limit), file.toString(), limit);
    }

    /** The lines of a stream (standard input, a test's stream); errors name it {@code name}. */
    public static TextLines of(InputStream in, String name, InputLimits.FileLimit limit) {
        return new TextLines(in, name, limit);
    }

    /** The whole of {@code file} as text, its lines joined by LF whatever ended them. */
    public static String read(Path file, InputLimits.FileLimit limit) throws IOException {
        try (TextLines lines = open(file, limit)) {
            StringBuilder text = new StringBuilder();
            String l;
            while ((l = lines.next()) != null) {
                if (lines.lineNumber() > 1) {
                    text.append('\n');
                }
                text.append(l);
            }
            return text.toString();
        }
    }

    /** The next line without its ending, or null at the end of the input. */
    public String next() throws IOException {
        if (!started) {
            started = true;
            skipByteOrderMark();
        }
        int b = read();
        if (afterCr && b == '\n') {
            b = read();
        }
        afterCr = false;
        if (b < 0) {
            return null;
        }
        lineNumber++;
        long start = offset - 1;
        int length = 0;
        while (b >= 0 && b != '\n' && b != '\r') {
            if (b == 0) {
                throw notText(start + length, "a NUL byte", start + length < 2 ? "; binary data or UTF-16?" : "");
            }
            if (length == limit.maxLineBytes()) {
                throw new InputFileException(name + ": line " + lineNumber + " is longer than "
                        + InputLimits.bytes(limit.maxLineBytes()) + ", the most for " + limit.what());
            }
            if (length == line.length) {
                line = Arrays.copyOf(line, (int) Math.min((long) line.length * 2, Integer.MAX_VALUE - 8));
            }
            line[length++] = (byte) b;
            b = read();
        }
        afterCr = b == '\r';
        return decode(start, length);
    }

    /** The number of the line {@link #next()} returned last, from 1. */
    public int lineNumber() {
        return lineNumber;
    }

    @Override
    public void close() throws IOException {
        in.close();
    }

    private String decode(long start, int length) throws InputFileException {
        ByteBuffer bytes = ByteBuffer.wrap(line, 0, length);
        CharBuffer chars = CharBuffer.allocate(length);
        decoder.reset();
        CoderResult r = decoder.decode(bytes, chars, true);
        if (!r.isError()) {
            r = decoder.flush(chars);
        }
        if (r.isError()) {
            int at = bytes.position();
            int bad = line[at] & 0xff;
            throw notText(start + at, String.format("byte 0x%02X", bad), "");
        }
        return chars.flip().toString();
    }

    private InputFileException notText(long at, String what, String hint) {
        return new InputFileException(name + ": not UTF-8 text (" + what + " at byte offset " + at + ", line " + lineNumber
                + hint + ")");
    }

    private void skipByteOrderMark() throws IOException {
        while (end - position < 3 && fill()) {
            // a short first read: keep filling until three bytes or the end
        }
        int available = end - position;
        int b0 = available > 0 ? buffer[position] & 0xff : -1, b1 = available > 1 ? buffer[position + 1] & 0xff : -1;
        if (available >= 3 && b0 == 0xEF && b1 == 0xBB && (buffer[position + 2] & 0xff) == 0xBF) {
            position += 3;
            offset += 3;
        } else if (b0 == 0xFF && b1 == 0xFE || b0 == 0xFE && b1 == 0xFF) {
            lineNumber = 1;
            throw notText(0, "a UTF-16 byte-order mark", "");
        }
    }

    private int read() throws IOException {
        if (position == end && !fill()) {
            return -1;
        }
        offset++;
        return buffer[position++] & 0xff;
    }

    /** Appends what the stream has to the buffer; false at the end of the stream. */
    private boolean fill() throws IOException {
        if (position == end) {
            position = 0;
            end = 0;
        } else if (end == buffer.length) {
            System.arraycopy(buffer, position, buffer, 0, end - position);
            end -= position;
            position = 0;
        }
        int n;
        do {
            n = in.read(buffer, end, buffer.length - end);
        } while (n == 0);
        if (n < 0) {
            return false;
        }
        end += n;
        return true;
    }
}
