package org.teddyx.cli.bench;

import java.io.PrintStream;
import java.util.List;
import org.teddyx.cli.Command;
import org.teddyx.cli.OptionValues;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.Shapes;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.Arcball;
import org.teddyx.render.CameraMatrices;
import org.teddyx.render.GpuMesh;
import org.teddyx.render.MeshBuffers;
import org.teddyx.render.MeshRenderer;
import org.teddyx.render.OffscreenRenderer;
import org.teddyx.render.ViewPose;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/**
 * {@code ./teddyx bench render}: frames per second of the Mesh Viewing Pane's scene, drawn
 * offscreen, for figures of a given number of triangles: vertex buffers filled once (what the
 * viewer does) beside the thesis's client-side arrays (its peer), with their ratio. Each frame
 * turns the figure a little and waits for OpenGL to finish ({@code glFinish}), so the figure is
 * really drawn every time. Needs an X display (Xvfb is enough).
 */
@CommandLine.Command(name = "render", description = "viewer frames per second offscreen: vertex buffers vs client arrays")
final class RenderBench implements Command {
    /** The figure turns about this unit axis, a little each frame. */
    private static final double[] TURN_AXIS = {0.3 / Math.sqrt(0.99), 0.9 / Math.sqrt(0.99), 0.3 / Math.sqrt(0.99)};

    @Option(names = "--triangles", paramLabel = "N,N,...", split = ",", converter = TriangleCount.class,
            description = "the figures' sizes, from 2 to 20000000 triangles (default 10000,100000,1000000)")
    private List<Integer> counts = List.of(10_000, 100_000, 1_000_000);

    @Option(names = "--seconds", paramLabel = "S", converter = Seconds.class, description = "seconds per measurement")
    private double seconds = 2;

    @Option(names = "--size", paramLabel = "WxH", converter = SizeWords.class, description = "the offscreen surface, at least 16x16 (default 640x480)")
    private Size size = new Size(640, 480);

    /** The offscreen surface's size in pixels. */
    record Size(int width, int height) { }

    /** One figure size of {@code --triangles}. */
    static final class TriangleCount implements CommandLine.ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            int n;
            try {
                n = Integer.parseInt(value.trim());
            } catch (NumberFormatException e) {
                throw new OptionValues.Refused(option -> "bad value " + Quoted.of(value) + " for " + option);
            }
            if (n < 2 || n > 20_000_000) {
                throw new OptionValues.Refused(option -> option + " " + n + " outside 2..20000000");
            }
            return n;
        }
    }

    /** {@code --seconds}: a positive, finite number. */
    static final class Seconds implements CommandLine.ITypeConverter<Double> {
        @Override
        public Double convert(String value) {
            try {
                double s = Double.parseDouble(value);
                if (s > 0 && Double.isFinite(s)) {
                    return s;
                }
            } catch (NumberFormatException e) {
                // refused below
            }
            throw new OptionValues.Refused(option -> option + " needs a positive number of seconds, got " + Quoted.of(value));
        }
    }

    /** {@code --size WxH}, each at least 16. */
    static final class SizeWords implements CommandLine.ITypeConverter<Size> {
        @Override
        public Size convert(String value) {
            String[] wh = value.split("x", -1);
            try {
                if (wh.length == 2 && Integer.parseInt(wh[0]) >= 16 && Integer.parseInt(wh[1]) >= 16) {
                    return new Size(Integer.parseInt(wh[0]), Integer.parseInt(wh[1]));
                }
            } catch (NumberFormatException e) {
                // refused below
            }
            throw new OptionValues.Refused(option -> option + " needs WxH, each at least 16, got " + Quoted.of(value));
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        int width = size.width(), height = size.height();
        if (!OffscreenRenderer.available() || java.awt.GraphicsEnvironment.isHeadless()) {
            err.println("teddyx bench render: needs an X display with OpenGL (run under xvfb-run)");
            return Command.FAILURE;
        }
        out.printf("viewer scene, %d x %d offscreen, %.1f s per measurement, glFinish every frame%n", width, height, seconds);
        out.printf("%12s %16s %16s %10s%n", "triangles", "VBO fps", "client-array fps", "VBO/client");
        for (int n : counts) {
            TriangleMesh figure = Shapes.torus(n);
            MeshBuffers buffers = MeshBuffers.of(figure);
            double vbo, arrays;
            try (OffscreenRenderer.Surface s = OffscreenRenderer.Surface.open(width, height)) {
                GpuMesh gpu = GpuMesh.upload(s.gl(), buffers);
                vbo = framesPerSecond(s, figure, seconds, gl -> gpu.draw(gl));
                arrays = framesPerSecond(s, figure, seconds, gl -> MeshRenderer.drawArrays(gl, buffers));
                gpu.dispose(s.gl());
            }
            out.printf("%12d %16.1f %16.1f %10.2f%n", figure.triangleCount(), vbo, arrays, vbo / arrays);
        }
        return Command.OK;
    }

    private static double framesPerSecond(OffscreenRenderer.Surface s, TriangleMesh figure, double seconds,
                                          java.util.function.Consumer<com.jogamp.opengl.GL2> draw) {
        double[] bounds = figure.bounds();
        // Warm up: the first frames compile the driver's state and touch every page of the buffers.
        for (int i = 0; i < 3; i++) {
            frame(s, bounds, i, draw);
        }
        long start = System.nanoTime(), end = start + (long) (seconds * 1e9);
        int frames = 0;
        long now;
        do {
            frame(s, bounds, frames, draw);
            frames++;
            now = System.nanoTime();
        } while (now < end);
        return frames / ((now - start) / 1e9);
    }

    private static void frame(OffscreenRenderer.Surface s, double[] bounds, int i,
                              java.util.function.Consumer<com.jogamp.opengl.GL2> draw) {
        double[] turn = Arcball.axisAngle(TURN_AXIS[0], TURN_AXIS[1], TURN_AXIS[2], 0.02 * i);
        CameraMatrices camera = CameraMatrices.fit(bounds, new ViewPose(turn, 1), s.width(), s.height());
        MeshRenderer.drawScene(s.gl(), camera, draw, null);
        s.gl().glFinish();
    }

}
