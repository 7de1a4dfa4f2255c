package org.teddyx.haptics.collision;

import org.ode4j.ode.DContactGeom;
import org.ode4j.ode.DContactGeomBuffer;
import org.ode4j.ode.DGeom;
import org.ode4j.ode.DSphere;
import org.ode4j.ode.OdeHelper;
import org.teddyx.haptics.Collider;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.mesh.Vec3;

/**
 * A mesh prepared for the servo loop: the graphic mesh (whose face normals the thesis's filter
 * reads), its sidedness and its ode4j geometry with a tool sphere. Built off the servo thread
 * (building a million-triangle model takes seconds), then handed to the {@link Collider}, which
 * swaps it in between two ticks. Once handed over, only the servo thread touches it: its sphere
 * geom moves on every query.
 */
public abstract class CollisionModel {
    /** Contacts ode4j may return per collide call; it keeps the deepest when there are more. */
    public static final int CONTACTS_PER_COLLIDE = 64;

    private final TriangleMesh mesh;
    private final Sidedness sidedness;
    /** ode4j's frame: {@code (p - origin) * odeScale}, so that the median edge is one unit long. */
    private final double ox, oy, oz;
    public final double odeScale;
    final DSphere sphere;
    public final DContactGeomBuffer buffer = new DContactGeomBuffer(CONTACTS_PER_COLLIDE);

    protected CollisionModel(TriangleMesh mesh) {
        this(mesh, Sidedness.of(mesh), odeFrame(mesh));
    }

    /**
     * A model in a given ode4j frame ({@link #odeFrame}), so that one whose geometry is partly
     * reused from an earlier model of an edited mesh ({@link ModelRefitter}) agrees with it.
     */
    CollisionModel(TriangleMesh mesh, Sidedness sidedness, double[] frame) {
        OdeRuntime.ensureStarted();
        if (mesh.triangleCount() == 0) {
            throw new IllegalArgumentException("a mesh with no triangles cannot be felt");
        }
        this.mesh = mesh;
        this.sidedness = sidedness;
        ox = frame[0];
        oy = frame[1];
        oz = frame[2];
        odeScale = frame[3];
        this.sphere = OdeHelper.createSphere(null, 1);
    }

    /** ode4j's frame for a mesh: the centre of its bounds and the scale that makes its median edge one unit. */
    static double[] odeFrame(TriangleMesh mesh) {
        if (mesh.triangleCount() == 0) {
            throw new IllegalArgumentException("a mesh with no triangles cannot be felt");
        }
        double[] b = mesh.bounds();
        return new double[] {(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, 1 / medianEdge(mesh)};
    }

    /**
     * GIMPACT computes in floats and takes a triangle whose squared cross product is below 1e-7 for
     * degenerate: its normal comes out zero and its contact is garbage. In metres, or in the units
     * of a finely tessellated scan, most triangles are that small. Scaling the mesh so its median
     * edge is one unit puts every reasonable triangle far above that limit while a million-triangle
     * mesh still spans only some hundreds of units, well inside float precision.
     */
    private static double medianEdge(TriangleMesh mesh) {
        int n = mesh.triangleCount();
        int samples = Math.min(n, 20_000);
        double[] edge = new double[samples];
        for (int i = 0; i < samples; i++) {
            int t = (int) ((long) i * n / samples);
            int a = mesh.corner(t, 0), c = mesh.corner(t, 1);
            double dx = mesh.x(c) - mesh.x(a), dy = mesh.y(c) - mesh.y(a), dz = mesh.z(c) - mesh.z(a);
            edge[i] = Vec3.length(dx, dy, dz);
        }
        java.util.Arrays.sort(edge);
        double median = edge[samples / 2];
        if (!(median > 0)) {
            throw new IllegalArgumentException("the mesh's triangles are degenerate (median edge " + median + ")");
        }
        return median;
    }

    /** The mesh's vertex positions in ode4j's frame, as the floats ode4j stores. */
    final float[] odePositions(int[] vertices, int count) {
        return odePositions(mesh, frame(), vertices, count);
    }

    /** The positions of {@code vertices} (null: the first {@code count}) of {@code mesh} in ode4j frame {@code frame}. */
    static float[] odePositions(TriangleMesh mesh, double[] frame, int[] vertices, int count) {
        double fx = frame[0], fy = frame[1], fz = frame[2], scale = frame[3];
        float[] f = new float[3 * count];
        for (int i = 0; i < count; i++) {
            int v = vertices == null ? i : vertices[i];
            f[3 * i] = (float) ((mesh.x(v) - fx) * scale);
            f[3 * i + 1] = (float) ((mesh.y(v) - fy) * scale);
            f[3 * i + 2] = (float) ((mesh.z(v) - fz) * scale);
        }
        return f;
    }

    /**
     * The model the Collider uses: the mesh split into small ode4j trimeshes behind a bounding
     * volume hierarchy of our own, so a query costs what the few nearby triangles cost.
     */
    public static CollisionModel prepare(TriangleMesh mesh) {
        return new ChunkedMeshModel(mesh, ChunkedMeshModel.DEFAULT_CHUNK_TRIANGLES);
    }

    /**
     * The thesis's model: the whole mesh as one ode4j trimesh in a space with the sphere,
     * {@code spaceCollide} for the bounding-box test, then {@code collide}. GIMPACT tests every
     * triangle's box on each call, so this is kept to compare against.
     */
    public static CollisionModel prepareWhole(TriangleMesh mesh) {
        return new WholeMeshModel(mesh);
    }

    public TriangleMesh mesh() {
        return mesh;
    }

    public Sidedness sidedness() {
        return sidedness;
    }

    /**
     * Collides a sphere of {@code radius} centred at mesh point (x, y, z) with the mesh, writing
     * the contacts (face indices of {@link #mesh()}) into {@code out}; returns their number.
     * Servo thread only.
     */
    public final int collide(double x, double y, double z, double radius, Contacts out) {
        out.clear();
        placeSphere(x, y, z, radius);
        collideSphere(x, y, z, radius, out);
        return out.count();
    }

    /** Places {@link #sphere} in ode4j's frame: centre (x, y, z) and {@code radius} in the mesh's. */
    public final void placeSphere(double x, double y, double z, double radius) {
        double s = odeScale;
        sphere.setRadius(radius * s);
        sphere.setPosition((x - ox) * s, (y - oy) * s, (z - oz) * s);
    }

    /** ode4j's frame of this model: origin x, y, z and scale. */
    public final double[] frame() {
        return new double[] {ox, oy, oz, odeScale};
    }

    /** Writes (x, y, z) of the mesh's frame in ode4j's frame into {@code out}. */
    public final void toOde(double x, double y, double z, double[] out) {
        out[0] = (x - ox) * odeScale;
        out[1] = (y - oy) * odeScale;
        out[2] = (z - oz) * odeScale;
    }

    /**
     * Collides {@link #sphere} with the mesh geometry; the sphere is already placed in ode4j's
     * frame, (x, y, z) and {@code radius} are its centre and radius in the mesh's frame.
     */
    protected abstract void collideSphere(double x, double y, double z, double radius, Contacts out);

    /**
     * Runs ode4j's {@code collide} for one trimesh geom against the sphere and copies the contacts,
     * mapping the geom's face index through {@code faceMap} (null when it is the mesh's own).
     */
    public final void collideGeom(DGeom trimesh, int[] faceMap, Contacts out) {
        collideGeom(trimesh, faceMap, null, out);
    }

    /**
     * As {@link #collideGeom(DGeom, int[], Contacts)}, the face index then mapped once more
     * through {@code keyMap} (null: not), for geometry whose faces are named by stable keys.
     */
    public final void collideGeom(DGeom trimesh, int[] faceMap, int[] keyMap, Contacts out) {
        addContacts(odeCollideGeom(trimesh), faceMap, keyMap, out);
    }

    /** ode4j's contacts of {@link #sphere} with {@code trimesh}, left in {@link #buffer}; returns their number. */
    public final int odeCollideGeom(DGeom trimesh) {
        return OdeHelper.collide(trimesh, sphere, CONTACTS_PER_COLLIDE, buffer);
    }

    /**
     * Adds the first {@code n} contacts of {@link #buffer} to {@code out}, in the mesh's frame, each
     * triangle index mapped through {@code faceMap} and then {@code keyMap} (either null: not).
     */
    public final void addContacts(int n, int[] faceMap, int[] keyMap, Contacts out) {
        double toMesh = 1 / odeScale;
        for (int i = 0; i < n; i++) {
            DContactGeom c = buffer.get(i);
            double nx = c.normal.get0(), ny = c.normal.get1(), nz = c.normal.get2();
            if (!(nx * nx + ny * ny + nz * nz > 0.25)) {
                continue; // a triangle GIMPACT found degenerate: no normal, and a made-up depth
            }
            int face = faceMap == null ? c.side1 : faceMap[c.side1];
            if (keyMap != null) {
                face = keyMap[face];
            }
            out.add(face, nx, ny, nz, c.depth * toMesh);
        }
    }

    /**
     * Only ode4j's {@code collide} calls of a query, contacts left in ode4j's buffer: the raw cost
     * of the collision engine, for benchmarks. Returns the number of contacts ode4j reported.
     */
    public final int odeCollideOnly(double x, double y, double z, double radius) {
        placeSphere(x, y, z, radius);
        return odeCollide(x, y, z, radius);
    }

    protected abstract int odeCollide(double x, double y, double z, double radius);

    /**
     * What the model is a state of: models of one figure being edited (made by one
     * {@link ModelRefitter}) share it, so the Collider can tell an edit from a new figure; null
     * for a model of its own.
     */
    public Object lineage() {
        return null;
    }

    /** Number of ode4j trimesh geoms the mesh is held in. */
    public abstract int geomCount();
}
