package org.teddyx.haptics.collision;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.teddyx.haptics.ForceShapingFacesTest;
import org.teddyx.haptics.Surfaces;
import org.teddyx.mesh.Icosphere;
import org.teddyx.mesh.TriangleMesh;

/**
 * A chunk's bounds hold every one of its triangles: checked against the closest point of each
 * triangle (the test oracle, Ericson 5.1.5) on the chunk's very floats, against GIMPACT's depth as
 * measured, and against each face normal, around the chunks of a smooth and a bumpy sphere.
 */
class ChunkBoundsTest {
    private static final double COS_10 = Math.cos(Math.toRadians(10)), SIN_10 = Math.sin(Math.toRadians(10));

    @Test
    void noTriangleOfAChunkLiesNearerThanTheDistanceBelowItsBounds() {
        int near = 0;
        for (Sample s : samples(7)) {
            double below = ChunkBounds.distanceBelow(s.bounds, 0, s.p[0], s.p[1], s.p[2]);
            double nearest = Double.POSITIVE_INFINITY;
            for (int t = 0; t < s.floats.triangleCount(); t++) {
                nearest = Math.min(nearest, Surfaces.distanceToTriangle(s.floats, t, s.p[0], s.p[1], s.p[2], new double[3]));
            }
            assertTrue(below <= nearest, "bound " + below + " above the nearest triangle's " + nearest + " at " + s.where());
            near += nearest < 2 * s.bounds[ChunkBounds.RADIUS] ? 1 : 0;
        }
        assertTrue(near > 1000, near + " samples near the chunks");
    }

    @Test
    void noTriangleOfAChunkIsDeeperThanTheDepthAboveItsBounds() {
        int touching = 0;
        double[] measure = new double[6];
        for (Sample s : samples(8)) {
            double r = s.r;
            double[] b = s.bounds;
            double above = ChunkBounds.depthAbove(b[0], b[1], b[2], b[ChunkBounds.RADIUS], b[ChunkBounds.AXIS], b[ChunkBounds.AXIS + 1],
                    b[ChunkBounds.AXIS + 2], b[ChunkBounds.COS], b[ChunkBounds.SIN], b[ChunkBounds.SLAB], s.p[0], s.p[1], s.p[2], r);
            for (int i = 0; i < s.chunk.triangles().length; i++) {
                double depth = GimpactDepth.depth(s.chunk, i, s.p[0], s.p[1], s.p[2], r, measure);
                if (depth == depth) {
                    touching++;
                    assertTrue(depth <= above, "depth " + depth + " above the bound " + above + " at " + s.where());
                }
            }
        }
        assertTrue(touching > 10_000, touching + " triangles touched");
    }

    @Test
    void aConeWithinTheAngleOfADirectionHoldsEveryFaceNormalOfTheChunk() {
        Random random = new Random(9);
        int within = 0, beyond = 0;
        for (Sample s : samples(9)) {
            double[] b = s.bounds;
            // A direction within some 12 degrees of the chunk's axis.
            double lx = b[ChunkBounds.AXIS] + 0.1 * random.nextGaussian(), ly = b[ChunkBounds.AXIS + 1] + 0.1 * random.nextGaussian(),
                    lz = b[ChunkBounds.AXIS + 2] + 0.1 * random.nextGaussian();
            double len = Math.sqrt(lx * lx + ly * ly + lz * lz);
            lx /= len;
            ly /= len;
            lz /= len;
            double cosAxis = lx * b[ChunkBounds.AXIS] + ly * b[ChunkBounds.AXIS + 1] + lz * b[ChunkBounds.AXIS + 2];
            if (!ChunkBounds.coneWithin(cosAxis, b[ChunkBounds.COS], b[ChunkBounds.SIN], COS_10, SIN_10)) {
                beyond++;
                continue;
            }
            within++;
            float[] pl = s.chunk.planes();
            for (int i = 0; i < s.chunk.triangles().length; i++) {
                double dot = lx * pl[12 * i] + ly * pl[12 * i + 1] + lz * pl[12 * i + 2];
                assertTrue(dot >= COS_10, "normal " + i + " at cosine " + dot + " from a direction its chunk's cone holds, " + s.where());
            }
        }
        assertTrue(within > 500 && beyond > 500, within + " within, " + beyond + " beyond");
    }

    /** A point near a chunk, a radius, the chunk, its bounds, and its triangles as a mesh of its own floats (ode4j's frame). */
    private record Sample(OdeChunk chunk, double[] bounds, TriangleMesh floats, double[] p, double r, String mesh) {
        String where() {
            return mesh + " (" + p[0] + ", " + p[1] + ", " + p[2] + ") r " + r;
        }
    }

    private static java.util.List<Sample> samples(long seed) {
        Random random = new Random(seed);
        java.util.List<Sample> out = new java.util.ArrayList<>();
        TriangleMesh[] meshes = {Icosphere.create(6, 1), ForceShapingFacesTest.bumpy(Icosphere.create(6, 1), 0.002, 3)};
        for (int m = 0; m < meshes.length; m++) {
            ChunkModel model = (ChunkModel) CollisionModel.prepare(meshes[m]);
            for (int k = 0; k < 2000; k++) {
                OdeChunk chunk = model.chunk(random.nextInt(model.geomCount()));
                double[] b = chunk.bounds();
                float[] v = chunk.vertices();
                double[] positions = new double[v.length];
                for (int i = 0; i < v.length; i++) {
                    positions[i] = v[i];
                }
                TriangleMesh floats = new TriangleMesh(positions, chunk.corners());
                // Within three chunk radii of the chunk's centre, more of them near its surface.
                double spread = b[ChunkBounds.RADIUS] * (random.nextBoolean() ? 3 : 1.2);
                double[] p = {b[0] + spread * random.nextGaussian() / 1.7, b[1] + spread * random.nextGaussian() / 1.7,
                    b[2] + spread * random.nextGaussian() / 1.7};
                double r = b[ChunkBounds.RADIUS] * (0.2 + 2 * random.nextDouble());
                out.add(new Sample(chunk, b, floats, p, r, m == 0 ? "smooth" : "bumpy"));
            }
        }
        return out;
    }
}
