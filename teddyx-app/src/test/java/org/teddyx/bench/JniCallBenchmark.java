package org.teddyx.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.HdalExtensions;
import org.teddyx.falcon.ServoOp;

/**
 * The two directions of the binding side by side (LWJGL's habit): a plain Java-to-native call,
 * and the native-to-Java upcall of {@code ServoOp.doIt()} the servo thread makes every tick,
 * measured in batches so the one downcall that starts a batch is spread over it.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class JniCallBenchmark {
    private static final int BATCH = 1000;

    private final ServoOp op = new ServoOp() {
        @Override
        public int doIt() {
            return HDAL.HDL_SERVOOP_CONTINUE;
        }
    };

    @Benchmark
    public void plainNativeCall() {
        HdalExtensions.emptyCall();
    }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int upcallDoIt() {
        return HdalExtensions.callDoIt(op, BATCH);
    }
}
