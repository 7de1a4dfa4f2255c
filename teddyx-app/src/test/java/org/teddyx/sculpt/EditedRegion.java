package org.teddyx.sculpt;

import java.util.Arrays;
import java.util.Locale;
import org.teddyx.geometry.halfedge.HalfEdgeMesh;
import org.teddyx.mesh.Distribution;

/**
 * The part of a figure a stroke edited, and its quality figures measured the way the figure-quality
 * bounds are stated: the triangles with a corner the stroke moved or created, plus the triangles
 * around those (their one-ring), so that the seam between the edit and the untouched surface
 * counts too. Taken as a snapshot of the positions before the stroke; handles stay put while
 * sculpting and new vertices take new slots, so "moved or created" is read off the slots.
 */
public final class EditedRegion {
    /** The bounds of the figure-quality issue. */
    public static final double MIN_ANGLE_P5 = 25, DIHEDRAL_P99 = 15, DIHEDRAL_MAX = 60, EDGE_SPREAD = 0.35;

    private final double[] before;
    private final int slots;

    private EditedRegion(HalfEdgeMesh mesh) {
        this.before = mesh.copyPositions();
        this.slots = mesh.vertexSlots();
    }

    /** Remembers the figure as it is before a stroke. */
    public static EditedRegion before(HalfEdgeMesh mesh) {
        return new EditedRegion(mesh);
    }

    /** Whether live vertex {@code v} was created or moved since the snapshot. */
    boolean edited(HalfEdgeMesh mesh, int v) {
        return v >= slots || mesh.x(v) != before[3 * v] || mesh.y(v) != before[3 * v + 1] || mesh.z(v) != before[3 * v + 2];
    }

    /** The triangle slots with an edited corner (the region without its one-ring). */
    public int[] changedFaces(HalfEdgeMesh mesh) {
        SlotSet faces = new SlotSet();
        for (int v = 0; v < mesh.vertexSlots(); v++) {
            if (!mesh.isVertexDeleted(v) && edited(mesh, v)) {
                int h0 = mesh.halfEdge(v), h = h0;
                do {
                    faces.add(mesh.face(h));
                    h = mesh.rotate(h);
                } while (h != h0);
            }
        }
        return faces.toArray();
    }

    /** The region's triangle slots: those with an edited corner and their one-ring. */
    public int[] faces(HalfEdgeMesh mesh) {
        SlotSet seeds = new SlotSet();
        for (int v = 0; v < mesh.vertexSlots(); v++) {
            if (!mesh.isVertexDeleted(v) && edited(mesh, v)) {
                seeds.add(v);
            }
        }
        // Every corner of a face with an edited corner is one ring out; their faces are the region.
        SlotSet ring = new SlotSet();
        for (int i = 0; i < seeds.size(); i++) {
            int v = seeds.get(i);
            ring.add(v);
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                ring.add(mesh.target(h));
                h = mesh.rotate(h);
            } while (h != h0);
        }
        SlotSet faces = new SlotSet();
        for (int i = 0; i < ring.size(); i++) {
            int v = ring.get(i);
            int h0 = mesh.halfEdge(v), h = h0;
            do {
                faces.add(mesh.face(h));
                h = mesh.rotate(h);
            } while (h != h0);
        }
        return faces.toArray();
    }

    /**
     * The figures of the same part of the figure before the stroke: on {@code original}, the mesh
     * the snapshot was taken of as it was then (same handles), the triangles with a corner the
     * stroke moved or removed, and their one-ring.
     */
    public Quality measureBefore(HalfEdgeMesh now, HalfEdgeMesh original) {
        SlotSet seeds = new SlotSet();
        for (int v = 0; v < slots; v++) {
            if (!original.isVertexDeleted(v) && (now.isVertexDeleted(v) || edited(now, v))) {
                seeds.add(v);
            }
        }
        SlotSet faces = new SlotSet();
        for (int i = 0; i < seeds.size(); i++) {
            int v = seeds.get(i);
            int h0 = original.halfEdge(v), h = h0;
            do {
                int w = original.target(h);
                int g0 = original.halfEdge(w), g = g0;
                do {
                    faces.add(original.face(g));
                    g = original.rotate(g);
                } while (g != g0);
                h = original.rotate(h);
            } while (h != h0);
        }
        return Quality.of(original, faces.toArray());
    }

    /** The quality figures of the region as the mesh is now. */
    public Quality measure(HalfEdgeMesh mesh) {
        return Quality.of(mesh, faces(mesh));
    }

    /** The quality figures of the triangles the stroke changed (the region without its one-ring). */
    public Quality measureChanged(HalfEdgeMesh mesh) {
        return Quality.of(mesh, changedFaces(mesh));
    }

    /**
     * The figures of a set of triangles, as {@code MeshQuality} states them for a whole figure:
     * each triangle's smallest angle (minimum and 5th percentile), the dihedral angle on every
     * edge of the set (the angle between the normals of its two faces, inside or across the
     * set's border), the edge-length spread (standard deviation over mean) of those edges, the
     * zero-area triangles and the turned-over ones (normal against the area-weighted normal of
     * the other faces at its corners).
     */
    public record Quality(int faces, double minAngle, double minAngleP5, double dihedralP95, double dihedralP99,
            double dihedralMax, double edgeSpread, int zeroArea, int inverted) {

        static Quality of(HalfEdgeMesh mesh, int[] faces) {
            SlotSet in = new SlotSet();
            for (int f : faces) {
                in.add(f);
            }
            double[] minAngles = new double[faces.length];
            double[] dihedral = new double[3 * faces.length];
            int edges = 0, zero = 0, inverted = 0;
            double sum = 0, squares = 0;
            double[] n = new double[3], o = new double[3];
            for (int i = 0; i < faces.length; i++) {
                int f = faces[i];
                int h = mesh.faceHalfEdge(f);
                int a = mesh.origin(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
                minAngles[i] = Math.toDegrees(Math.min(angle(mesh, a, b, c), Math.min(angle(mesh, b, c, a), angle(mesh, c, a, b))));
                mesh.faceCross(f, n);
                double longest = Math.max(length2(mesh, a, b), Math.max(length2(mesh, b, c), length2(mesh, c, a)));
                if (norm(n) < 1e-12 * longest) {
                    zero++;
                }
                if (turnedOver(mesh, f, n)) {
                    inverted++;
                }
                for (int k = 0, g = h; k < 3; k++, g = mesh.next(g)) {
                    int other = mesh.face(HalfEdgeMesh.twin(g));
                    // Each edge once: from the face with the smaller slot, or from the only face in the set.
                    if (in.contains(other) && other < f) {
                        continue;
                    }
                    double len = Math.sqrt(length2(mesh, mesh.origin(g), mesh.target(g)));
                    sum += len;
                    squares += len * len;
                    mesh.faceCross(other, o);
                    double ln = norm(n), lo = norm(o);
                    if (ln > 0 && lo > 0) {
                        double cos = (n[0] * o[0] + n[1] * o[1] + n[2] * o[2]) / (ln * lo);
                        dihedral[edges] = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
                    }
                    edges++;
                }
            }
            Arrays.sort(minAngles);
            double[] d = Arrays.copyOf(dihedral, edges);
            Arrays.sort(d);
            double mean = edges == 0 ? 0 : sum / edges;
            double spread = edges == 0 ? 0 : Math.sqrt(Math.max(0, squares / edges - mean * mean)) / mean;
            return new Quality(faces.length, faces.length == 0 ? Double.NaN : minAngles[0],
                    faces.length == 0 ? Double.NaN : Distribution.rank(minAngles, 0.05),
                    edges == 0 ? 0 : Distribution.rank(d, 0.95), edges == 0 ? 0 : Distribution.rank(d, 0.99),
                    edges == 0 ? 0 : d[edges - 1], spread, zero, inverted);
        }

        /** Whether the region meets every bound of the figure-quality issue. */
        public boolean meetsBounds() {
            return minAngleP5 >= MIN_ANGLE_P5 && dihedralP99 <= DIHEDRAL_P99 && dihedralMax <= DIHEDRAL_MAX
                    && edgeSpread <= EDGE_SPREAD && zeroArea == 0 && inverted == 0;
        }

        /** The bounds it misses, in words (empty when it meets them all). */
        public String misses() {
            StringBuilder s = new StringBuilder();
            if (!(minAngleP5 >= MIN_ANGLE_P5)) {
                s.append(String.format(Locale.ROOT, " smallest angle p5 %.1f < %.0f;", minAngleP5, MIN_ANGLE_P5));
            }
            if (!(dihedralP99 <= DIHEDRAL_P99)) {
                s.append(String.format(Locale.ROOT, " dihedral p99 %.1f > %.0f;", dihedralP99, DIHEDRAL_P99));
            }
            if (!(dihedralMax <= DIHEDRAL_MAX)) {
                s.append(String.format(Locale.ROOT, " dihedral max %.1f > %.0f;", dihedralMax, DIHEDRAL_MAX));
            }
            if (!(edgeSpread <= EDGE_SPREAD)) {
                s.append(String.format(Locale.ROOT, " edge spread %.3f > %.2f;", edgeSpread, EDGE_SPREAD));
            }
            if (zeroArea > 0) {
                s.append(" ").append(zeroArea).append(" zero-area faces;");
            }
            if (inverted > 0) {
                s.append(" ").append(inverted).append(" inverted faces;");
            }
            return s.toString().trim();
        }

        public String row() {
            return String.format(Locale.ROOT, "%6d %8.2f %8.2f %8.2f %8.2f %8.2f %7.3f %5d %5d", faces, minAngle, minAngleP5,
                    dihedralP95, dihedralP99, dihedralMax, edgeSpread, zeroArea, inverted);
        }

        public static String header() {
            return String.format(Locale.ROOT, "%6s %8s %8s %8s %8s %8s %7s %5s %5s", "faces", "minAngle", "angleP5", "dihP95",
                    "dihP99", "dihMax", "spread", "zero", "inv");
        }

        private static boolean turnedOver(HalfEdgeMesh mesh, int f, double[] n) {
            double[] c = new double[3];
            double sx = 0, sy = 0, sz = 0;
            int h = mesh.faceHalfEdge(f);
            for (int k = 0; k < 3; k++, h = mesh.next(h)) {
                int v = mesh.origin(h);
                int g0 = mesh.halfEdge(v), g = g0;
                do {
                    int other = mesh.face(g);
                    if (other != f) {
                        mesh.faceCross(other, c);
                        // Area times unit normal: half the cross product.
                        sx += c[0];
                        sy += c[1];
                        sz += c[2];
                    }
                    g = mesh.rotate(g);
                } while (g != g0);
            }
            double ln = norm(n);
            return ln > 0 && (n[0] * sx + n[1] * sy + n[2] * sz) / ln < 0;
        }
    }

    private static double angle(HalfEdgeMesh m, int p, int q, int r) {
        double ux = m.x(q) - m.x(p), uy = m.y(q) - m.y(p), uz = m.z(q) - m.z(p);
        double vx = m.x(r) - m.x(p), vy = m.y(r) - m.y(p), vz = m.z(r) - m.z(p);
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
    }

    private static double length2(HalfEdgeMesh m, int a, int b) {
        double dx = m.x(a) - m.x(b), dy = m.y(a) - m.y(b), dz = m.z(a) - m.z(b);
        return dx * dx + dy * dy + dz * dz;
    }

    private static double norm(double[] v) {
        return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
}
