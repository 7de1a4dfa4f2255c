package org.teddyx.e2e;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import org.teddyx.io.AtomicFile;

/**
 * A child JVM for {@link InterruptedWriteTest}: starts an atomic write of {@code args[0]}, writes
 * part of it, says {@code writing} on stdout and then waits forever, to be interrupted by a signal.
 */
public final class SlowWriteMain {
    private SlowWriteMain() {}

    public static void main(String[] args) throws Exception {
        AtomicFile.write(Path.of(args[0]), out -> {
            out.write("the first half".getBytes(StandardCharsets.UTF_8));
            out.flush();
            System.out.println("writing");
            System.out.flush();
            try {
                new CountDownLatch(1).await();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
    }
}
