package org.teddyx.feel;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import org.teddyx.io.AtomicFile;

/**
 * Time, device position and force of every servo tick, for replaying and studying a session: the
 * servo thread writes into arrays allocated up front (it allocates nothing; ticks past the capacity
 * are counted, not kept), and {@link #writeCsv} writes them once the session is over, atomically.
 */
public final class SessionRecording {
    private final double[] rows;
    private final int capacity;
    private volatile int count;
    private volatile long dropped;

    /** @param capacity the most ticks to keep (a 1 kHz loop: 1000 per second) */
    public SessionRecording(int capacity) {
        if (capacity <= 0) {
            throw new IllegalArgumentException("capacity must be positive, got " + capacity);
        }
        this.capacity = capacity;
        this.rows = new double[7 * capacity];
    }

    /** Servo thread only: one tick (s, m, N). */
    void add(double seconds, double[] position, double[] force) {
        int n = count;
        if (n == capacity) {
            dropped++;
            return;
        }
        int o = 7 * n;
        rows[o] = seconds;
        rows[o + 1] = position[0];
        rows[o + 2] = position[1];
        rows[o + 3] = position[2];
        rows[o + 4] = force[0];
        rows[o + 5] = force[1];
        rows[o + 6] = force[2];
        count = n + 1; // volatile write after the row: a reader that sees the count sees the row
    }

    /** Ticks kept. */
    public int size() {
        return count;
    }

    /** Ticks that came after the recording was full. */
    public long dropped() {
        return dropped;
    }

    /** Column {@code c} (0 t, 1-3 x y z, 4-6 fx fy fz) of row {@code i}. */
    public double value(int i, int c) {
        if (i < 0 || i >= count || c < 0 || c > 6) {
            throw new IndexOutOfBoundsException("row " + i + " of " + count + ", column " + c);
        }
        return rows[7 * i + c];
    }

    /**
     * Writes {@code t,x,y,z,fx,fy,fz} (seconds, metres in the device frame, newtons sent) per
     * tick to {@code target}, through a temporary file beside it renamed into place.
     */
    public void writeCsv(Path target) throws IOException {
        AtomicFile.write(target, out -> {
            BufferedWriter w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
            w.write("t,x,y,z,fx,fy,fz\n");
            int n = count;
            for (int i = 0; i < n; i++) {
                int o = 7 * i;
                w.write(String.format(Locale.ROOT, "%.6f,%.7f,%.7f,%.7f,%.6f,%.6f,%.6f%n", rows[o], rows[o + 1], rows[o + 2],
                        rows[o + 3], rows[o + 4], rows[o + 5], rows[o + 6]));
            }
            w.flush();
        });
    }
}
