package org.teddyx.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.teddyx.falcon.FalconKinematics;

/**
 * What the Falcon driver computes every servo tick, through JNI: the forward kinematics (Newton's
 * method on the inverse kinematics, from the workspace centre) and the force to motor commands
 * (forward kinematics again, then J^T F), beside their peer, the closed-form inverse kinematics.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class FalconKinematicsBenchmark {
    private final double[] position = {0.012, -0.008, 0.131};
    private final double[] theta = new double[3];
    private final double[] out = new double[3];
    private final double[] force = {1.0, -2.0, 0.5};
    private final int[] commands = new int[3];

    @Benchmark
    public double inverseKinematics() {
        FalconKinematics.inverse(position, theta);
        return theta[0];
    }

    @Benchmark
    public double forwardKinematics() {
        FalconKinematics.forward(-250, 120, -40, out);
        return out[0];
    }

    @Benchmark
    public int forceToMotorCommands() {
        FalconKinematics.motorCommands(-250, 120, -40, force, commands);
        return commands[0];
    }
}
