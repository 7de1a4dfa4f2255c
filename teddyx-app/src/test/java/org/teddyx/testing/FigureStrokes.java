package org.teddyx.testing;

import java.io.IOException;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.teddyx.geometry.TestPolygons;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.stroke.StrokeFiles;
import org.teddyx.samples.Samples;

/**
 * The strokes the figure-quality figures are measured on, by family: the built-in samples, the
 * test strokes, the shared corpus's polygons (when the corpus is there) and seeded random blobs.
 */
public final class FigureStrokes {
    /** A stroke with the family it belongs to and its name. */
    public record Named(String family, String name, Stroke stroke) {}

    private FigureStrokes() {}

    public static List<Named> samples() {
        List<Named> out = new ArrayList<>();
        for (String name : Samples.names()) {
            out.add(new Named("sample", name, Samples.stroke(name)));
        }
        return out;
    }

    /** The strokes under the test resources' {@code strokes/}. */
    public static List<Named> testStrokes() throws IOException {
        URL dir = FigureStrokes.class.getResource("/strokes");
        if (dir == null) {
            throw new IllegalStateException("test resource strokes/ is missing");
        }
        try {
            return read("test stroke", Path.of(dir.toURI()), ".json", Integer.MAX_VALUE);
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * The corpus's valid polygons of at most {@code maxPoints} points (its self-intersecting and
     * triangle-soup files are left out), or none when {@code shared} has no corpus.
     */
    public static List<Named> corpus(Path shared, int maxPoints) throws IOException {
        Path dir = shared.resolve("corpus").resolve("polygons");
        return Files.isDirectory(dir) ? read("corpus", dir, ".dat", maxPoints) : List.of();
    }

    /** {@code count} smooth star-shaped blobs with radius noise, from {@code seed}. */
    public static List<Named> blobs(long seed, int count) {
        Random random = new Random(seed);
        List<Named> out = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            int n = 40 + random.nextInt(260);
            out.add(new Named("random blob", "blob " + seed + "/" + i + " (" + n + " points)", TestPolygons.blob(random, n, 0.3)));
        }
        return out;
    }

    /** A circle of {@code n} points, radius {@code r}, centred on the origin, slightly perturbed off cocircularity. */
    public static Stroke circle(int n, double r) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n + 0.001 * Math.sin(7.0 * i);
            x[i] = r * Math.cos(a);
            y[i] = r * Math.sin(a);
        }
        return Stroke.of(x, y, null);
    }

    private static List<Named> read(String family, Path dir, String suffix, int maxPoints) throws IOException {
        List<Named> out = new ArrayList<>();
        try (Stream<Path> files = Files.list(dir)) {
            for (Path file : files.filter(f -> f.toString().endsWith(suffix)).sorted().toList()) {
                try {
                    Stroke s = StrokeFiles.read(file);
                    if (s.size() <= maxPoints) {
                        out.add(new Named(family, file.getFileName().toString(), s));
                    }
                } catch (InvalidStrokeException e) {
                    // the corpus's deliberately broken files
                }
            }
        }
        return out;
    }
}
