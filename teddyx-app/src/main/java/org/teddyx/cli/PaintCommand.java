package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.teddyx.falcon.DeviceCapabilities;
import org.teddyx.feel.DeviceKind;
import org.teddyx.feel.FeelSession;
import org.teddyx.feel.TouchPath;
import org.teddyx.geometry.halfedge.NonManifoldMeshException;
import org.teddyx.geometry.pipeline.FigureOptions;
import org.teddyx.geometry.pipeline.TeddyPipeline;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.haptics.HapticSettings;
import org.teddyx.haptics.ViewTransform;
import org.teddyx.io.AtomicFile;
import org.teddyx.mesh.ExportPlacement;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.VertexColors;
import org.teddyx.mesh.io.MeshExport;
import org.teddyx.mesh.io.MeshFiles;
import org.teddyx.sculpt.PaintBrush;
import org.teddyx.sculpt.SculptOptions;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./teddyx paint FIGURE --device simulated [--seconds N] [--color #rrggbb] [--radius F]
 * [--hardness H] -o OUT.ply}: the haptic paintbrush without a window. The simulated Falcon's path
 * ({@link TouchPath}, the one {@code feel} replays) is followed tick by tick at the servo rate, so
 * the result depends on the path alone, never on the clock; where the tool touches, it paints
 * ({@link PathPainting}), and the figure is written with its colours.
 */
@CommandLine.Command(name = "paint", description = "paint a figure with the haptic brush along the simulated Falcon's path (tick by tick,"
        + " no clock), felt as a light contact with friction; writes the painted figure (PLY keeps the colours)")
final class PaintCommand implements Command {
    /** Brush radius, as a fraction of the figure's longest side, unless --radius says otherwise. */
    static final double DEFAULT_RADIUS = 0.08;

    @Parameters(paramLabel = "FIGURE|STROKE", description = "a mesh (OBJ, PLY, STL) or a stroke file, inflated")
    @WhenMissing("name the figure: a mesh (OBJ, PLY, STL) or a stroke file")
    private Path input;

    @Option(names = "--device", paramLabel = "simulated", converter = SimulatedOnly.class,
            description = "the simulated device's path, the only one painted on (a real device paints in the window)")
    private DeviceKind simulated = DeviceKind.SIMULATED;

    @Option(names = "--seconds", paramLabel = "N", converter = OptionValues.PaintSeconds.class, description = "how long the path lasts")
    private double seconds = 3;

    @Option(names = {"--color", "--colour"}, paramLabel = "#rrggbb", converter = Colour.class, description = "the paint (default #c04020)")
    private int color = 0xc04020;

    @Option(names = "--radius", paramLabel = "F", converter = OptionValues.BrushRadius.class,
            description = "the brush radius, as a fraction of the figure's longest side")
    private double radius = DEFAULT_RADIUS;

    @Option(names = "--hardness", paramLabel = "H", converter = OptionValues.BrushHardness.class,
            description = "how sharply the paint fades at the brush's rim")
    private double hardness = 0.5;

    @CommandLine.Mixin
    private ExportArguments exportArgs = new ExportArguments();

    @Option(names = {"-o", "--output"}, paramLabel = "OUT.ply", required = true, description = "the file to write")
    @WhenMissing("name the output with -o OUT.ply")
    private Path target;

    /** {@code --color #rrggbb}. */
    static final class Colour implements CommandLine.ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            try {
                return VertexColors.parse(value);
            } catch (IllegalArgumentException e) {
                throw new OptionValues.Refused(option -> option + ": " + e.getMessage());
            }
        }
    }

    /** {@code --device}: the simulated one; a real one paints in the window. */
    static final class SimulatedOnly implements CommandLine.ITypeConverter<DeviceKind> {
        @Override
        public DeviceKind convert(String value) {
            DeviceKind kind = DeviceKind.parse(value);
            if (kind != DeviceKind.SIMULATED) {
                throw new IllegalArgumentException("paint runs the simulated device's path; a " + kind.title()
                        + " paints in the window (./teddyx gui --device " + value + ", Paint menu)");
            }
            return kind;
        }
    }

    @Override
    public int run(PrintStream out, PrintStream err) throws Exception {
        MeshExport export = exportArgs.export(target);
        AtomicFile.check(target);
        String name = input.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean meshFile = name.endsWith(".obj") || name.endsWith(".ply") || name.endsWith(".stl");
        TriangleMesh figure;
        try {
            figure = meshFile ? MeshFiles.read(input).mesh()
                    : TeddyPipeline.ofPolygon(StrokeInput.load(input, true, -1), FigureOptions.DEFAULT).mesh();
        } catch (InvalidStrokeException e) {
            err.println("teddyx paint: " + e.getMessage());
            return BAD_INPUT;
        }
        if (meshFile) {
            export = export.fromFile(); // a file's figure is in its own frame: left in place
        }
        DeviceCapabilities device = DeviceCapabilities.NOVINT_FALCON;
        ViewTransform view = ViewTransform.fit(figure.bounds(), device, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1},
                FeelSession.FIT_MARGIN);
        double cursor = HapticSettings.DEFAULT_CURSOR_RADIUS;
        TouchPath path;
        try {
            path = TouchPath.plan(figure, view, device.workspace(), cursor, FeelCommand.PRESS_FRACTION * cursor, seconds, false);
        } catch (IllegalArgumentException e) {
            err.println("teddyx paint: " + input + ": " + e.getMessage());
            return BAD_INPUT;
        }
        PaintBrush brush = new PaintBrush(color, radius * ExportPlacement.longestSide(figure), hardness);
        PathPainting.Result r;
        try {
            r = PathPainting.run(figure, SculptOptions.defaults(), brush, path, view,
                    HapticSettings.defaults(org.teddyx.haptics.ForceModel.THESIS, device));
        } catch (NonManifoldMeshException e) {
            err.println("teddyx paint: " + input + ": " + e.getMessage());
            return BAD_INPUT;
        }
        Map<String, String> header = new LinkedHashMap<>();
        header.put("generator", "teddyx paint");
        header.put("figure", String.valueOf(input.getFileName()));
        header.put("brush", VertexColors.format(color) + ", radius " + radius + " of the longest side, hardness " + hardness);
        export.write(r.figure(), null, header, target);
        out.printf(Locale.ROOT, "paint: %s, %d triangles; brush %s, radius %.3g, hardness %.2f; path %.2f s, %d servo ticks%n",
                input.getFileName(), figure.triangleCount(), VertexColors.format(color), brush.radius(), hardness, path.seconds(),
                r.ticks());
        out.printf(Locale.ROOT, "touched %d ticks in %d strokes, painted %d of %d vertices%n", r.contactTicks(), r.strokes(),
                r.paintedVertices(), r.figure().vertexCount());
        out.printf(Locale.ROOT, "felt: push max %.3f N, friction mean %.3f N while sliding (light contact %.0f %% of the clay's"
                + " stiffness, friction %.2f)%n", r.maxPush(), r.meanFriction(), 100 * org.teddyx.haptics.PaintFeel.LIGHTNESS,
                org.teddyx.haptics.PaintFeel.FRICTION);
        out.println("wrote " + target);
        return OK;
    }
}
