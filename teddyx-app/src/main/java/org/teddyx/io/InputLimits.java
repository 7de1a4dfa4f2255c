package org.teddyx.io;

/**
 * The most TeddyX accepts from a user, in one place, so that bad or hostile input is refused
 * with one line before any work instead of running out of memory, stack or precision deep inside
 * the pipeline. The README's Command line section lists the same figures.
 */
public final class InputLimits {
    private InputLimits() {}

    /** How much of a file is read, and how long one of its lines may be, for one kind of file. */
    public record FileLimit(String what, long maxBytes, int maxLineBytes) {
        /** The limit in words, e.g. {@code 64 MiB}. */
        public String size() {
            return bytes(maxBytes);
        }
    }

    /**
     * A stroke file (JSON or {@code .dat}): 64 MiB, a million points at full precision in either
     * format ({@link #MAX_STROKE_POINTS}). One line may take the whole file (a minified JSON stroke).
     */
    public static final FileLimit STROKE_FILE = new FileLimit("a stroke file", 64L << 20, 64 << 20);

    /**
     * An OBJ mesh: 512 MiB, several times the 1.3-million-triangle meshes the haptics benchmark
     * reads; a line (a statement, before continuation lines are joined) is at most 1 MiB.
     */
    public static final FileLimit OBJ_FILE = new FileLimit("an OBJ mesh", 512L << 20, 1 << 20);

    /**
     * A PLY mesh: 512 MiB like an OBJ one; its header (ASCII lines up to {@code end_header}) is at
     * most 1 MiB. An element count the rest of the file cannot hold is refused at its header line.
     */
    public static final FileLimit PLY_FILE = new FileLimit("a PLY mesh", 512L << 20, 1 << 20);

    /** An STL mesh: 512 MiB (ten million binary triangles); an ASCII STL line is at most 1 MiB. */
    public static final FileLimit STL_FILE = new FileLimit("an STL mesh", 512L << 20, 1 << 20);

    /** Lines read from standard input ({@code falcon kinematics}): endless, but each at most 64 KiB. */
    public static final FileLimit INPUT_LINES = new FileLimit("a line of input", Long.MAX_VALUE, 64 << 10);

    /** A size in words: {@code 64 MiB}, {@code 64 KiB} or a number of bytes. */
    public static String bytes(long n) {
        if (n % (1L << 20) == 0) {
            return (n >> 20) + " MiB";
        }
        return n % (1L << 10) == 0 ? (n >> 10) + " KiB" : n + " bytes";
    }

    /**
     * Points in one stroke as read or drawn: a sketched stroke has a few hundred to a few thousand,
     * a traced scan or a GIS boundary up to a million. The stroke filter thins it first (its
     * default spacing, 1.5 % of the stroke's diagonal, leaves a few hundred points of any smooth
     * outline), so only {@link #MAX_FIGURE_POINTS} need fit the later stages.
     */
    public static final int MAX_STROKE_POINTS = 1_000_000;

    /**
     * Points left after the filter that a figure is made from: the triangulation and the
     * inflation take memory in proportion (the arcs of a million points would take gigabytes), so
     * a stroke that keeps more is refused before they start.
     */
    public static final int MAX_FIGURE_POINTS = 100_000;

    /**
     * The largest magnitude of a coordinate in a stroke or an OBJ mesh. With |x| at most 1e9 a
     * difference is at most 2e9, the in-circle determinant (fourth powers of differences) stays
     * below 1e38 and the inflation's squared distances and heights far inside the range of a
     * double, so neither the exact predicates nor the surface computations can overflow.
     */
    public static final double MAX_COORDINATE = 1e9;

    /**
     * The smallest a stroke or a mesh may measure across (the larger side of its box), the
     * smallest {@code --size} writes: below it the figure's own tolerances, which are shares of
     * its size, come near the doubles' smallest numbers (a star 1e-80 across did not triangulate,
     * a mesh 1e-100 across came out of {@code refine} with every face of zero area).
     */
    public static final double MIN_EXTENT = 1e-6;

    /**
     * The smallest a stroke or a mesh may measure across as a share of its farthest coordinate
     * from the origin: a double carries some 16 digits, and a star 2.4 units across a hundred
     * million units away came out of {@code inflate} with its faces folded over (10 million away
     * it creased, a million away it was the figure made at the origin).
     */
    public static final double MIN_EXTENT_TO_DISTANCE = 1e-6;

    /**
     * Why points whose box is {@code extent} across, {@code distance} from the origin at most, are
     * not accepted ({@link #MIN_EXTENT}, {@link #MIN_EXTENT_TO_DISTANCE}), or null when they are.
     * An extent of 0 passes: the callers say what a single point or a line lacks.
     */
    public static String extentProblem(double extent, double distance) {
        if (extent > 0 && extent < MIN_EXTENT) {
            return String.format(java.util.Locale.ROOT, "it is %.3g across, less than %s, the smallest accepted: scale it up",
                    extent, "1e-6");
        }
        if (extent > 0 && extent < MIN_EXTENT_TO_DISTANCE * distance) {
            return String.format(java.util.Locale.ROOT,
                    "it is %.3g across but %.3g from the origin, more than a million times its size, where a number's digits"
                            + " cannot hold its shape: move it nearer the origin", extent, distance);
        }
        return null;
    }

    /** {@link #MAX_COORDINATE} as error messages state the range. */
    public static final String COORDINATE_RANGE = "-1e9..1e9";

    /** Nesting of arrays and objects in a JSON stroke file (the app writes 2 levels). */
    public static final int MAX_JSON_DEPTH = 64;

    /** Characters of the user's input an error message quotes at most ({@link Quoted}). */
    public static final int QUOTED_CHARACTERS = 40;

    /** The range of a numeric command-line option, both ends included. */
    public record Range(double min, double max) {
        public boolean contains(double v) {
            return v >= min && v <= max; // false for NaN
        }
    }

    /** {@code --elevation}: the elevation factor (the thesis uses 1 to 4). */
    public static final Range ELEVATION = new Range(0.01, 100);
    /** {@code --roundness}: points inserted into each arc. */
    public static final Range ROUNDNESS = new Range(0, 64);
    /** {@code --iterations} of {@code inflate} and {@code humps}: rounds of B-spline smoothing. */
    public static final Range SMOOTHING_ITERATIONS = new Range(0, 1000);
    /** {@code refine --iterations} and {@code inflate --refine-iterations}: refinement passes. */
    public static final Range REFINE_ITERATIONS = new Range(0, 1000);
    /** {@code --min-distance}: the stroke filter's spacing, in the stroke's units. */
    public static final Range MIN_DISTANCE = new Range(0, MAX_COORDINATE);
    /** {@code --size}: the exported figure's longest side, in the file's units (millimetres for STL). */
    public static final Range EXPORT_SIZE = new Range(1e-6, 1e6);
    /** {@code paint --radius}: the brush's radius as a fraction of the figure's longest side. */
    public static final Range BRUSH_RADIUS = new Range(0.001, 1);
    /** {@code paint --hardness}: 0 fades from the centre out, 1 paints solid to the rim. */
    public static final Range BRUSH_HARDNESS = new Range(0, 1);
    /** {@code smooth --radius}: the brush's radius, in the figure's own units. */
    public static final Range SMOOTHING_RADIUS = new Range(1e-9, MAX_COORDINATE);
    /** {@code add --blend}: the seam's blend radius, in the figure's own units (0: a sharp seam). */
    public static final Range BLEND_RADIUS = new Range(0, MAX_COORDINATE);
    /** {@code smooth --rounds}: rounds of Taubin's smoothing under the scribble. */
    public static final Range SMOOTHING_ROUNDS = new Range(1, 1000);
    /** {@code paint --seconds}: how long the simulated device paints. */
    public static final Range PAINT_SECONDS = new Range(0.01, 3600);

    /** {@code feel --seconds}: how long the haptic session runs. */
    public static final Range FEEL_SECONDS = new Range(0.5, 3600);
    /** {@code bench figure --runs}: timed runs of each route and size. */
    public static final Range BENCH_RUNS = new Range(1, 10_000);
    /** {@code bench figure --warm-ups}: untimed runs before them. */
    public static final Range BENCH_WARM_UPS = new Range(0, 10_000);
}
