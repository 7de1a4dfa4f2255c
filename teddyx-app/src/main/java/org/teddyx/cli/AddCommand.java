package org.teddyx.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.teddyx.geometry.joining.InvalidJoinException;
import org.teddyx.geometry.joining.Join;
import org.teddyx.geometry.joining.JoinDepth;
import org.teddyx.geometry.joining.Joining;
import org.teddyx.geometry.joining.NewPart;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.io.InputLimits;
import org.teddyx.io.Quoted;
import org.teddyx.mesh.MeshQuality;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.io.MeshExport;

/**
 * {@code ./teddyx add FIGURE.obj STROKE [--depth front|back|through|Z] [--blend R] [--report] -o OUT.obj}:
 * a new part joined to a figure (Monster Mash's parts). STROKE is a closed stroke in the figure
 * file's own x-y plane (the figure seen along its z axis), inflated by the pipeline as
 * {@code inflate} would ({@link NewPart}), lying over the stroke in the figure's frame (not
 * centred), and moved in z to the depth asked for; the two are merged into one closed surface
 * with a blended seam.
 */
final class AddCommand implements Command {
    @Override
    public String name() {
        return "add";
    }

    @Override
    public String synopsis() {
        return "add FIGURE.obj STROKE [--depth front|back|through|Z] [--blend R] [--report] " + ExportArguments.SYNOPSIS
                + " -o OUT.obj|OUT.ply|OUT.stl";
    }

    @Override
    public String summary() {
        return "add a part inflated from a closed stroke (the figure's x-y plane) in front of the figure (default), behind it,"
                + " through it or moved by Z, merged into one closed figure with a seam blended over R (default 3% of its size)";
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws Exception {
        FigureEditArguments edit = new FigureEditArguments();
        JoinDepth depth = JoinDepth.FRONT;
        double blend = Double.NaN;
        for (int i = 0; i < args.size(); i++) {
            int used = edit.accept(args, i);
            if (used >= 0) {
                i = used;
                continue;
            }
            String a = args.get(i);
            switch (a) {
                case "--depth" -> {
                    String word = OptionValues.value(args, ++i, a);
                    depth = JoinDepth.parse(word);
                    if (depth == null) {
                        throw new UsageException("--depth takes front, back, through or a z offset, not " + Quoted.of(word));
                    }
                }
                case "--blend" -> blend = OptionValues.number(args, ++i, a, InputLimits.BLEND_RADIUS);
                default -> throw new UsageException("unexpected argument " + Quoted.of(a));
            }
        }
        FigureEditArguments.Inputs inputs = edit.read("add", "the figure to add to", "the new part's stroke", err);
        if (inputs == null) {
            return BAD_INPUT;
        }
        Path in = edit.figure, strokeFile = edit.polyline, target = edit.target;
        TriangleMesh figure = inputs.figure();
        MeshExport export = inputs.export();
        // Prepared as inflate prepares it: a .dat polygon as given, a JSON stroke filtered; errors name the file.
        boolean dat = strokeFile.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".dat");
        TriangleMesh part;
        try {
            part = NewPart.of(inputs.polyline(), dat ? 0 : -1);
        } catch (InvalidStrokeException e) {
            throw e.prefixed(strokeFile.getFileName() + ": ");
        }
        if (Double.isNaN(blend)) {
            blend = Joining.defaultBlend(figure);
        }
        long start = System.nanoTime();
        Join join;
        try {
            join = Joining.join(figure, part, depth, blend);
        } catch (InvalidJoinException e) {
            err.println("teddyx add: " + in.getFileName() + " and " + strokeFile.getFileName() + ": " + e.getMessage());
            return BAD_INPUT;
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        Map<String, String> header = new LinkedHashMap<>();
        header.put("command", "add");
        header.put("input", in.getFileName().toString());
        header.put("stroke", strokeFile.getFileName().toString());
        header.put("depth", depth.word() + String.format(Locale.ROOT, " (the part moved by z %+.6g)", join.offset()));
        header.put("blend", String.format(Locale.ROOT, "%.6g", blend));
        export.write(join.mesh(), null, header, target);
        if (edit.report) {
            double v0 = MeshQuality.volume(figure), vp = MeshQuality.volume(part), v1 = MeshQuality.volume(join.mesh());
            out.printf(Locale.ROOT, "%s: %d triangles, volume %.6g; new part: %d triangles, volume %.6g, moved by z %+.6g (%s);"
                    + " joined: %d triangles, volume %.6g (%.1f%% of the sum); grid step %.4g (%d points, %d triangles extracted),"
                    + " blend %.4g; %.2f s%n", in, figure.triangleCount(), v0, part.triangleCount(), vp, join.offset(), depth.word(),
                    join.mesh().triangleCount(), v1, 100 * v1 / (v0 + vp), join.spacing(), join.gridPoints(), join.extractedTriangles(),
                    blend, seconds);
            out.println("quality: " + MeshQuality.of(join.mesh()).describe());
        }
        return OK;
    }
}
